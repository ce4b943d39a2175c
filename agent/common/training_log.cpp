#include "agent/common/training_log.h"

#include <cerrno>
#include <cstring>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mjnav::agent {

TrainingLog::TrainingLog(std::filesystem::path file, std::string header)
    : file_(std::move(file)), header_(std::move(header)) {}

void TrainingLog::Start(bool resume, const std::function<bool(const std::string& row)>& keep) {
  if (out_.is_open()) out_.close();
  std::string kept = header_;
  if (resume) {
    std::ifstream in(file_);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      if (in.eof()) break;  // no newline: cut short by a full disk or a kill
      if (keep(line)) kept += line + "\n";
    }
  }
  WriteFileAtomic(file_, kept);
}

void TrainingLog::Append(const std::string& row) {
  if (!out_.is_open()) out_.open(file_, std::ios::app);
  out_ << row;
  Check();
}

void TrainingLog::Flush() {
  if (!out_.is_open()) return;
  out_.flush();
  Check();
}

void TrainingLog::Check() {
  if (!out_.good()) throw WriteError(file_.string() + ": write failed: " + std::strerror(errno));
}

}  // namespace mjnav::agent
