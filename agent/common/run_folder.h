#pragma once
// A training run's folder, the same for every learned agent: checkpoint.pt (the last work),
// best.pt (the actor-critic agents': the best by training success), run.json (the last
// checkpoint's meta, for people) and log.csv, whose rows start with the stage (or phase) and the
// epoch (or update) they belong to. Rank 0 alone writes it. No torch here.

#include <cstdint>
#include <filesystem>
#include <string>

#include "agent/common/training_log.h"
#include "core/json_io.h"

namespace mjnav::agent {

class RunFolder {
 public:
  static constexpr const char* kCheckpoint = "checkpoint.pt";
  static constexpr const char* kBest = "best.pt";
  static constexpr const char* kRunJson = "run.json";
  static constexpr const char* kLog = "log.csv";

  RunFolder(std::filesystem::path dir, std::string log_header);

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path checkpoint() const { return dir_ / kCheckpoint; }
  std::filesystem::path best() const { return dir_ / kBest; }
  TrainingLog& log() { return log_; }

  /// Opens the folder to write (created if need be; a folder it created goes again when this
  /// fails). A fresh run (`resume` false) drops an earlier checkpoint.pt and best.pt and starts
  /// log.csv with its header alone. A resumed run keeps the log rows of the work its checkpoint
  /// holds: those at or before (`stage`, `step`) by their first two columns (none when `resumed`
  /// is false: --resume found no checkpoint; best.pt goes then too). A row cut short goes.
  void Start(bool resume, bool resumed, int stage, int64_t step);

  /// run.json, the checkpoint's meta beside it.
  void WriteRunJson(const Json& meta) const;

 private:
  std::filesystem::path dir_;
  TrainingLog log_;
};

}  // namespace mjnav::agent
