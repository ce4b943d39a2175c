#include "agent/actor_critic/baseline_run.h"

#include "agent/common/checkpoint.h"
#include "agent/common/model_inputs.h"
#include "core/error.h"

namespace mjnav::agent {

namespace fs = std::filesystem;

fs::path BaselinePolicyFile(const fs::path& run_dir) {
  for (const char* name : {"best.pt", "checkpoint.pt"})
    if (fs::exists(run_dir / name)) return run_dir / name;
  MJNAV_FAIL(run_dir.string() << ": no best.pt or checkpoint.pt (not a training run)");
}

void LoadBaselineWeights(const fs::path& file, Encoder& encoder, ActorCriticNet& net) {
  if (encoder.is_empty())  // TD-Semantic: no shared encoder
    LoadModules(file, {{"net", &net}});
  else
    LoadModules(file, {{"encoder", encoder.get()}, {"net", &net}});
}

BaselineRun LoadBaselineCheckpoint(const fs::path& file, torch::Device device) {
  Json meta = ReadCheckpointMeta(file, kAgentCheckpointFormat);
  JsonField m(meta, file.string());
  BaselineRun run;
  run.config = BaselineConfig::FromJson(m["model"]);
  run.modality = m["options"]["modality"].String();
  if (run.config.TakesImages()) {
    MJNAV_CHECK(ImageFeatureChannels(run.modality) == run.config.in_channels,
                file.string() << ": options.modality " << run.modality << " does not fit model.in_channels "
                              << run.config.in_channels);
    run.net = MakeActorCriticNet(run.config);
    LoadBaselineWeights(file, run.encoder, *run.net);
    run.net->to(device);
    run.net->eval();
    return run;
  }
  run.encoder_config = ModelConfig::FromJson(m["encoder"]);
  MJNAV_CHECK(ChannelsOf(run.modality) == run.encoder_config.in_channels,
              file.string() << ": options.modality " << run.modality << " does not fit the encoder's "
                            << run.encoder_config.in_channels << " channels");
  MJNAV_CHECK(run.encoder_config.feature == run.config.feature,
              file.string() << ": model.feature " << run.config.feature << ", the encoder gives "
                            << run.encoder_config.feature);
  run.encoder = Encoder(run.encoder_config.encoder, run.encoder_config.in_channels, run.encoder_config.feature);
  run.net = MakeActorCriticNet(run.config);
  LoadBaselineWeights(file, run.encoder, *run.net);
  run.encoder->to(device);
  run.net->to(device);
  run.encoder->eval();
  run.net->eval();
  return run;
}

}  // namespace mjnav::agent
