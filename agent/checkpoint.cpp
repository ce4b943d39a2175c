#include "agent/checkpoint.h"

#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mjnav::agent {

namespace {

/// The meta of either kind of mjnav checkpoint, with "model" and "options" objects.
Json ReadAnyMeta(const std::filesystem::path& file) {
  MJNAV_CHECK(std::filesystem::is_regular_file(file), file.string() << ": no checkpoint");
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(file.string());
    c10::IValue meta;
    MJNAV_CHECK(archive.try_read("meta", meta) && meta.isString(),
                file.string() << ": not an mjnav checkpoint (no 'meta')");
    Json j = ParseJson(meta.toStringRef(), file.string() + ": meta");
    MJNAV_CHECK(j.is_object() && (j.value("format", "") == kNeoNavCheckpointFormat ||
                                  j.value("format", "") == kAgentCheckpointFormat),
                file.string() << ": not an mjnav checkpoint");
    // Every reader of the meta relies on these two being objects.
    for (const char* field : {"model", "options"})
      MJNAV_CHECK(j.contains(field) && j[field].is_object(),
                  file.string() << ": meta." << field << ": missing or not an object");
    if (j["format"] == kAgentCheckpointFormat)
      MJNAV_CHECK(j["model"].contains("agent") && j["model"]["agent"].is_string(),
                  file.string() << ": meta.model.agent: missing or not a string");
    return j;
  } catch (const c10::Error& e) {
    MJNAV_FAIL(file.string() << ": cannot read the checkpoint (truncated or not a torch archive)");
  } catch (const Json::exception& e) {
    MJNAV_FAIL(file.string() << ": damaged checkpoint meta: " << e.what());
  }
}

std::string AgentOf(const Json& meta) {
  // ReadCheckpointMeta checked that meta.model.agent is a string for agent checkpoints.
  return meta.at("format") == kNeoNavCheckpointFormat ? "neonav" : meta.at("model").at("agent").get<std::string>();
}

}  // namespace

Json ReadCheckpointMeta(const std::filesystem::path& file, const std::string& format) {
  Json j = ReadAnyMeta(file);
  MJNAV_CHECK(j["format"] == format, file.string() << ": a checkpoint of " << AgentOf(j) << ", not of "
                                                   << (format == kNeoNavCheckpointFormat ? "NeoNav" : "a baseline"));
  return j;
}

std::string CheckpointAgent(const std::filesystem::path& file) { return AgentOf(ReadAnyMeta(file)); }

void WriteArchiveFile(const std::filesystem::path& file, torch::serialize::OutputArchive& archive) {
  std::ostringstream bytes;
  archive.save_to(bytes);
  WriteFileAtomic(file, bytes.str());
}

void LoadModules(const std::filesystem::path& file,
                 const std::vector<std::pair<const char*, torch::nn::Module*>>& modules) {
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(file.string());
    for (const auto& [name, module] : modules) {
      torch::serialize::InputArchive part;
      archive.read(name, part);
      module->load(part);
    }
  } catch (const c10::Error& e) {
    MJNAV_FAIL(file.string() << ": the weights do not fit this model (" << e.what_without_backtrace() << ")");
  }
}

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
  run.encoder = Encoder(run.config);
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

torch::Tensor EncodeAll(Encoder& encoder, const torch::Tensor& images, torch::Device device) {
  constexpr int64_t kBatch = 256;
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> parts;
  for (int64_t begin = 0; begin < images.size(0); begin += kBatch)
    parts.push_back(encoder->forward(images.narrow(0, begin, std::min(kBatch, images.size(0) - begin)).to(device)));
  return torch::cat(parts, 0);
}

}  // namespace mjnav::agent
