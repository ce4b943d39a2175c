#include "agent/common/checkpoint.h"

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

}  // namespace mjnav::agent
