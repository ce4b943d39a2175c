#pragma once
// A run's log.csv: one header line, then rows appended as training goes; on --resume only the
// rows of the work the checkpoint holds are kept (a row cut short by a kill or a full disk
// goes too). No torch here.

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace mjnav::agent {

class TrainingLog {
 public:
  TrainingLog(std::filesystem::path file, std::string header);
  /// Writes the header alone (a fresh run), or keeps the complete rows `keep` accepts.
  void Start(bool resume, const std::function<bool(const std::string& row)>& keep);
  /// Appends one row (with its newline); fails naming the file when the write fails.
  void Append(const std::string& row);
  /// Flushes what was appended (before a checkpoint claims it); fails like Append.
  void Flush();
  const std::filesystem::path& file() const { return file_; }

 private:
  void Check();
  std::filesystem::path file_;
  std::string header_;
  std::ofstream out_;
};

}  // namespace mjnav::agent
