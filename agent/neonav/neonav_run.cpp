#include "agent/neonav/neonav_run.h"

#include "agent/common/checkpoint.h"
#include "agent/common/modality.h"
#include "core/error.h"

namespace mjnav::agent {

void LoadWeights(const std::filesystem::path& file, Encoder& encoder, NeoNavHeads& heads, GoalChecker* checker) {
  std::vector<std::pair<const char*, torch::nn::Module*>> modules = {{"encoder", encoder.get()}, {"heads", heads.get()}};
  if (checker) modules.push_back({"checker", checker->get()});
  LoadModules(file, modules);
}

GoalChecker MakeGoalChecker(const ModelConfig& config) {
  return GoalChecker(config.feature, config.views, config.goal_checker);
}

LoadedRun LoadRun(const std::filesystem::path& run_dir, torch::Device device) {
  const auto file = run_dir / "checkpoint.pt";
  MJNAV_CHECK(std::filesystem::exists(file), run_dir.string() << ": no checkpoint.pt (not a training run)");
  Json meta = ReadCheckpointMeta(file);
  LoadedRun run;
  run.config = ModelConfig::FromJson(JsonField(meta, file.string())["model"]);
  JsonField options = JsonField(meta, file.string())["options"];
  run.modality = options.Has("modality") ? options["modality"].String() : "depth";
  ChannelsOf(run.modality);
  run.encoder = Encoder(run.config.encoder, run.config.in_channels, run.config.feature);
  run.heads = NeoNavHeads(run.config);
  if (run.config.goal_checker > 0) {
    JsonField m(meta, file.string());
    MJNAV_CHECK(m["stage"].Int(1, 3) == 3, file.string() << ": the goal checker has not been trained yet (stage "
                                                           << m["stage"].Int(1, 3) << " of 3)");
    run.checker = MakeGoalChecker(run.config);
    run.checker_threshold = m["goal_checker"]["threshold"].Number();
    if (!(run.checker_threshold >= 0 && run.checker_threshold <= 1))
      m["goal_checker"]["threshold"].Fail("must be in [0, 1]");
  }
  LoadWeights(file, run.encoder, run.heads, run.checker ? &run.checker : nullptr);
  run.encoder->to(device);
  run.heads->to(device);
  run.encoder->eval();
  run.heads->eval();
  if (run.checker) {
    run.checker->to(device);
    run.checker->eval();
  }
  return run;
}

}  // namespace mjnav::agent
