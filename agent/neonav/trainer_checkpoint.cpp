// NeoNav training: its checkpoint saved and read back to resume, and the weights of another run
// to start from (agent/neonav/neonav_trainer.h).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "agent/common/checkpoint.h"
#include "agent/common/compute_threads.h"
#include "agent/common/data_parallel.h"
#include "agent/common/device.h"
#include "agent/common/model_inputs.h"
#include "agent/common/optimizer_state.h"
#include "agent/common/run_folder.h"
#include "agent/common/training_samples.h"
#include "agent/neonav/goal_checker.h"
#include "agent/neonav/neonav_model.h"
#include "agent/neonav/neonav_run.h"
#include "agent/neonav/train.h"
#include "benchmark/split.h"
#include "benchmark/task_sampler.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/rng.h"
#include "dataset/dataset_folder.h"
#include "dataset/native_format.h"

#include "agent/neonav/neonav_trainer.h"

namespace mjnav::agent::neonav {

void Trainer::StartFromRun(const fs::path& run, Progress& p) {
  LoadedRun from = LoadRun(run, device_);
  const fs::path file = run / kCheckpoint;
  Json meta = ReadCheckpointMeta(file);
  JsonField m(meta, file.string());
  MJNAV_CHECK(from.config.goal == "view", "--encoder " << run.string() << ": a label-goal run; give a NeoNav run of target views");
  MJNAV_CHECK(m["stage"].Int() >= 2, "--encoder " << run.string() << ": its stage 1 has not finished");
  MJNAV_CHECK(from.modality == opt_.modality,
              "--encoder " << run.string() << ": trained on " << from.modality << ", this run takes " << opt_.modality);
  for (const char* field : {"encoder", "in_channels", "image_size", "feature", "action_fc", "preset"})
    MJNAV_CHECK(from.config.ToJson()[field] == opt_.model.ToJson()[field],
                "--encoder " << run.string() << ": model config field " << field << ": " << from.config.ToJson()[field].dump()
                             << " there, " << opt_.model.ToJson()[field].dump() << " here");
  MJNAV_CHECK(from.config.classifier_layers == opt_.model.classifier_layers,
              "--encoder " << run.string() << ": model config field classifier_layers differs");
  torch::NoGradGuard no_grad;
  auto copy = [](torch::nn::Module& to, torch::nn::Module& source, const std::vector<std::string>& prefixes) {
    auto params = source.named_parameters(), buffers = source.named_buffers();
    auto wanted = [&](const std::string& name) {
      return prefixes.empty() || std::any_of(prefixes.begin(), prefixes.end(), [&](const std::string& x) { return name.rfind(x, 0) == 0; });
    };
    for (auto& t : to.named_parameters())
      if (wanted(t.key())) t.value().copy_(params[t.key()]);
    for (auto& t : to.named_buffers())
      if (wanted(t.key())) t.value().copy_(buffers[t.key()]);
  };
  copy(*encoder_, *from.encoder, {});
  copy(*heads_, *from.heads, {"c_action", "classifier"});
  p.stage = 2;
  p.epoch = 0;
  p.stage1_epochs = 0;
  p.stage1_accuracy = m["stage1_accuracy"].Number();
  if (leader()) std::printf("stage 1 from %s (validation accuracy %.3f there)\n", run.c_str(), p.stage1_accuracy);
}

void Trainer::StartFromTrained(const fs::path& run, Progress& p) {
  const fs::path file = run / kCheckpoint;
  MJNAV_CHECK(fs::exists(file), "--start-from " << run.string() << ": no checkpoint.pt (not a training run)");
  Json meta = ReadCheckpointMeta(file);
  JsonField m(meta, file.string());
  MJNAV_CHECK(m["stage"].Int(1, 3) >= 2, "--start-from " << run.string() << ": its stage 1 has not finished");
  ModelConfig from = ModelConfig::FromJson(m["model"]), mine = opt_.model;
  from.goal_checker = mine.goal_checker = 0;  // what this run may add
  from.act = mine.act = "argmax";
  const std::string diff = mine.FirstDifference(from);
  MJNAV_CHECK(diff.empty(), "--start-from " << run.string() << ": model config field " << diff);
  JsonField options = m["options"];
  const std::string modality = options.Has("modality") ? options["modality"].String() : "depth";
  MJNAV_CHECK(modality == opt_.modality,
              "--start-from " << run.string() << ": trained on " << modality << ", this run takes " << opt_.modality);
  LoadWeights(file, encoder_, heads_);
  p.stage = 2;
  p.epoch = m["epoch"].Int(0, kMaxEpochs);
  p.stage1_epochs = m["stage1_epochs"].Int(0, kMaxEpochs);
  p.stage1_accuracy = m["stage1_accuracy"].Number();
  if (leader())
    std::printf("stages 1 and 2 from %s (%d stage-2 epochs there)\n", run.c_str(), p.epoch);
}

void Trainer::SaveCheckpoint(const torch::optim::Optimizer& optimizer, const Progress& p) {
  if (dp_ && dp_->world() > 1) {
    std::vector<torch::Tensor> weights = encoder_->parameters();
    for (auto& t : heads_->parameters()) weights.push_back(t);
    dp_->KeepInStep(weights, "stage " + std::to_string(p.stage) + " epoch " + std::to_string(p.epoch));
  }
  if (!leader()) return;  // the other ranks hold the same weights
  Json meta = {{"format", kNeoNavCheckpointFormat}, {"model", opt_.model.ToJson()},
               {"options", opt_.ToJson()}, {"stage", p.stage}, {"epoch", p.epoch},
               {"stage1_epochs", p.stage1_epochs}, {"stage1_accuracy", p.stage1_accuracy},
               {"software_version", MJNAV_VERSION}};
  if (p.stage == 3) meta["goal_checker"] = CheckerJson();
  torch::serialize::OutputArchive archive, enc, heads, optim, checker;
  encoder_->save(enc);
  heads_->save(heads);
  if (checker_) {
    checker_->save(checker);
    archive.write("checker", checker);
  }
  SaveOptimizerState(optimizer, optim);
  archive.write("encoder", enc);
  archive.write("heads", heads);
  archive.write("optimizer", optim);
  archive.write("meta", c10::IValue(meta.dump()));
  folder_.log().Flush();
  WriteArchiveFile(folder_.checkpoint(), archive);
  folder_.WriteRunJson(meta);
}

bool Trainer::LoadCheckpoint(torch::optim::Optimizer* optimizer, Progress& p) {
  const fs::path file = folder_.checkpoint();
  if (!fs::exists(file)) return false;
  Json meta = ReadCheckpointMeta(file);
  JsonField m(meta, file.string());
  ModelConfig saved = ModelConfig::FromJson(m["model"]);
  std::string diff = opt_.model.FirstDifference(saved);
  MJNAV_CHECK(diff.empty(), file.string() << ": model config field " << diff
                                          << " (the checkpoint was trained with another config)");
  // Everything but the epoch limits must match: raising a limit continues training longer.
  Json options = opt_.ToJson();
  options.erase("stage1_epochs");
  options.erase("stage2_epochs");
  for (auto it = options.begin(); it != options.end(); ++it)
    MJNAV_CHECK(meta["options"].contains(it.key()) && meta["options"][it.key()] == it.value(),
                file.string() << ": option " << it.key() << ": " << it.value().dump()
                              << " here, " << meta["options"].value(it.key(), Json()).dump()
                              << " in the checkpoint (--resume continues the same run)");
  CheckResumedWorldSize(meta["options"], opt_.ranks, file.string());
  p.stage = m["stage"].Int(1, checker_ ? 3 : 2);
  p.epoch = m["epoch"].Int(0, kMaxEpochs);
  p.stage1_epochs = m["stage1_epochs"].Int(0, kMaxEpochs);
  p.stage1_accuracy = m["stage1_accuracy"].Number();
  if (!(p.stage1_accuracy >= 0 && p.stage1_accuracy <= 1)) m["stage1_accuracy"].Fail("must be in [0, 1]");
  LoadWeights(file, encoder_, heads_, checker_ ? &checker_ : nullptr);
  if (p.stage == 3) {
    JsonField c = m["goal_checker"];
    checker_report_.threshold = c["threshold"].Number();
    checker_report_.precision = c["precision"].Number();
    checker_report_.recall = c["recall"].Number();
    checker_report_.auc = c["auc"].Number();
    checker_report_.calibration_pairs = c["calibration_pairs"].Int(0);
    checker_report_.final_loss = c["final_loss"].Number();
    calibration_source_ = c["calibration"].String();
  }
  if (optimizer) {
    torch::serialize::InputArchive archive, optim;
    archive.load_from(file.string());
    archive.read("optimizer", optim);
    LoadOptimizerState(*optimizer, optim);
  }
  return true;
}

}  // namespace mjnav::agent::neonav
