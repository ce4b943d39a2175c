// The actor-critic loop's checkpoints (agent/actor_critic/actor_critic_trainer.h): saved at every
// chunk (and best.pt), read back to resume with the same options.

#include <chrono>
#include <cmath>
#include <cstdio>

#include "agent/actor_critic/actor_critic_net.h"
#include "agent/actor_critic/actor_critic_train.h"
#include "agent/actor_critic/actor_critic_trainer.h"
#include "agent/actor_critic/baseline_run.h"
#include "agent/common/checkpoint.h"
#include "agent/common/compute_threads.h"
#include "agent/common/data_parallel.h"
#include "agent/common/device.h"
#include "agent/common/encoder.h"
#include "agent/common/model_inputs.h"
#include "agent/common/optimizer_state.h"
#include "agent/common/run_folder.h"
#include "agent/common/training_samples.h"
#include "agent/neonav/neonav_run.h"
#include "benchmark/metrics.h"
#include "benchmark/split.h"
#include "benchmark/task_sampler.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "dataset/dataset_folder.h"
#include "dataset/native_format.h"

namespace mjnav::agent::actor_critic {

void ActorCriticTrainer::SaveCheckpoint(const fs::path& file, const torch::optim::Optimizer* optimizer,
                                        const Progress& p, int optimizer_phase) {
  if (dp_->world() > 1) {
    std::vector<torch::Tensor> weights = net_->parameters();
    if (!images_are_features_)
      for (auto& t : encoder_->parameters()) weights.push_back(t);
    dp_->KeepInStep(weights, std::string(PhaseName(p.phase)) + " update " + std::to_string(p.update));
  }
  if (!leader()) return;  // the other ranks hold the same weights
  Json meta = {{"format", kAgentCheckpointFormat}, {"model", config_.ToJson()},
               {"encoder", images_are_features_ ? Json() : encoder_config_.ToJson()},
               {"options", opt_.ToJson()}, {"phase", p.phase}, {"update", p.update},
               {"best_success", p.best_success}, {"last_success", p.last_success}, {"last_spl", p.last_spl},
               {"optimizer_of", OptimizerOf(optimizer_phase)}, {"software_version", MJNAV_VERSION}};
  torch::serialize::OutputArchive archive, enc, body, optim;
  if (!images_are_features_) {
    encoder_->save(enc);
    archive.write("encoder", enc);
  }
  net_->save(body);
  archive.write("net", body);
  if (optimizer) {
    SaveOptimizerState(*optimizer, optim);
    archive.write("optimizer", optim);
  }
  archive.write("meta", c10::IValue(meta.dump()));
  folder_.log().Flush();
  WriteArchiveFile(file, archive);
  if (file.filename() == kCheckpoint) folder_.WriteRunJson(meta);
}

bool ActorCriticTrainer::LoadCheckpoint(Progress& p) {
  const fs::path file = folder_.checkpoint();
  if (!fs::exists(file)) return false;
  Json meta = ReadCheckpointMeta(file, kAgentCheckpointFormat);
  JsonField m(meta, file.string());
  const std::string diff = config_.FirstDifference(BaselineConfig::FromJson(m["model"]));
  MJNAV_CHECK(diff.empty(), file.string() << ": model config field " << diff
                                          << " (the checkpoint was trained with another config)");
  // Everything but the phase lengths must match: raising one continues training longer.
  Json options = opt_.ToJson(), saved = meta["options"];
  for (Json* j : {&options, &saved})
    if (j->contains("schedule") && (*j)["schedule"].is_object())
      for (const char* key : {"model_updates", "bc_updates", "updates"}) (*j)["schedule"].erase(key);
  const std::string option_diff = FirstMemberDifference(options, saved);
  MJNAV_CHECK(option_diff.empty(), file.string() << ": option " << option_diff << " (--resume continues the same run)");
  CheckResumedWorldSize(saved, opt_.ranks, file.string());
  p.phase = m["phase"].Int(kModelPhase, kActorCriticPhase);
  p.update = int64_t(m["update"].Number());
  if (!(p.update >= 0 && p.update <= kMaxUpdates)) m["update"].Fail("is out of range");
  p.best_success = m["best_success"].Number();
  p.last_success = m["last_success"].Number();
  p.last_spl = m["last_spl"].Number();
  p.optimizer_of = m["optimizer_of"].String();
  // The encoder the run started with (frozen, or as --joint left it), not the encoder run's now.
  const ModelConfig encoder = images_are_features_ ? encoder_config_ : ModelConfig::FromJson(m["encoder"]);
  if (!encoder_config_.FirstDifference(encoder).empty()) {
    encoder_config_ = encoder;
    encoder_ = Encoder(encoder_config_.encoder, encoder_config_.in_channels, encoder_config_.feature);
    encoder_->to(device_);
  }
  LoadBaselineWeights(file, encoder_, *net_);
  return true;
}

void ActorCriticTrainer::LoadOptimizer(torch::optim::Optimizer& optimizer, const Progress& p) {
  // The policy's state carries from behaviour cloning into actor-critic; the environment
  // model's stays behind.
  if (p.optimizer_of != OptimizerOf(p.phase)) return;
  const fs::path file = folder_.checkpoint();
  try {
    torch::serialize::InputArchive archive, optim;
    archive.load_from(file.string());
    MJNAV_CHECK(archive.try_read("optimizer", optim), file.string() << ": no optimiser state");
    LoadOptimizerState(optimizer, optim);
  } catch (const c10::Error& e) {
    MJNAV_FAIL(file.string() << ": the optimiser state does not fit (" << e.what_without_backtrace() << ")");
  }
}

}  // namespace mjnav::agent::actor_critic
