#include "agent/common/run_folder.h"

#include <cstdio>
#include <system_error>

#include "core/atomic_file.h"

namespace mjnav::agent {

namespace fs = std::filesystem;

RunFolder::RunFolder(fs::path dir, std::string log_header)
    : dir_(std::move(dir)), log_(dir_ / kLog, std::move(log_header)) {}

void RunFolder::Start(bool resume, bool resumed, int stage, int64_t step) {
  OutputDir out(dir_, "--out");
  std::error_code ec;
  if (!resume || !resumed) {
    fs::remove(best(), ec);
    if (!resume) fs::remove(checkpoint(), ec);
  }
  log_.Start(resume && resumed, [&](const std::string& row) {
    int s = 0;
    long long k = 0;
    if (std::sscanf(row.c_str(), "%d,%lld", &s, &k) != 2) return false;
    return s < stage || (s == stage && k <= step);
  });
  out.Keep();
}

void RunFolder::WriteRunJson(const Json& meta) const { WriteJsonFile(dir_ / kRunJson, meta); }

}  // namespace mjnav::agent
