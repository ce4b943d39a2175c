#include "core/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#include "core/error.h"

namespace fs = std::filesystem;

namespace mjnav {
namespace {

std::string UniqueSuffix() { return ".tmp-" + std::to_string(::getpid()); }

}  // namespace

void WriteFileAtomic(const fs::path& path, std::string_view bytes) {
  fs::path temp = path;
  temp += UniqueSuffix();
  {
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (f == nullptr) throw WriteError(path.string() + ": cannot write: " + std::strerror(errno));
    size_t written = std::fwrite(bytes.data(), 1, bytes.size(), f);
    bool ok = written == bytes.size() && std::fflush(f) == 0;
    int error = errno;
    if (std::fclose(f) != 0 && ok) {
      ok = false;
      error = errno;
    }
    if (!ok) {
      std::remove(temp.c_str());
      throw WriteError(path.string() + ": write failed: " + std::strerror(error));
    }
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw WriteError(path.string() + ": cannot rename into place: " + ec.message());
  }
}

std::string ReadFile(const fs::path& path) {
  std::error_code ec;
  MJNAV_CHECK(!fs::is_directory(path, ec), path.string() << ": is a folder, expected a file");
  std::ifstream in(path, std::ios::binary);
  MJNAV_CHECK(in.good(), path.string() << ": cannot open: " << std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  MJNAV_CHECK(!in.bad(), path.string() << ": read failed");
  return bytes;
}

void EnsureWritableDir(const fs::path& dir, const std::string& what) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  MJNAV_CHECK(!ec, what << " " << dir.string() << ": cannot create directory: " << ec.message());
  MJNAV_CHECK(fs::is_directory(dir), what << " " << dir.string() << ": not a directory");
  MJNAV_CHECK(::access(dir.c_str(), W_OK | X_OK) == 0,
              what << " " << dir.string() << ": not writable: " << std::strerror(errno));
}

OutputDir::OutputDir(fs::path dir, const std::string& what) : dir_(std::move(dir)) {
  std::error_code ec;
  for (fs::path p = fs::absolute(dir_, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_.insert(created_.begin(), p);
    if (p == p.parent_path()) break;
  }
  EnsureWritableDir(dir_, what);
}

OutputDir::~OutputDir() {
  if (keep_) return;
  std::error_code ec;
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) {
    if (!fs::is_directory(*it, ec) || !fs::is_empty(*it, ec)) break;
    fs::remove(*it, ec);
  }
}

StagingDir::StagingDir(fs::path final_path) : final_(std::move(final_path)) {
  staging_ = final_;
  staging_ += ".partial" + UniqueSuffix();
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  MJNAV_CHECK(!ec, staging_.string() << ": cannot create directory: " << ec.message());
}

StagingDir::~StagingDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void StagingDir::Commit() {
  std::error_code ec;
  if (fs::exists(final_)) {
    fs::path old = final_;
    old += ".old" + UniqueSuffix();
    fs::rename(final_, old, ec);
    MJNAV_CHECK(!ec, final_.string() << ": cannot replace: " << ec.message());
    fs::rename(staging_, final_, ec);
    fs::remove_all(old);
  } else {
    fs::rename(staging_, final_, ec);
  }
  MJNAV_CHECK(!ec, final_.string() << ": cannot move into place: " << ec.message());
  committed_ = true;
}

StagingFile::StagingFile(fs::path final_path) : final_(std::move(final_path)) {
  staging_ = final_;
  staging_ += ".partial" + UniqueSuffix();
  std::error_code ec;
  fs::remove(staging_, ec);
}

StagingFile::~StagingFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(staging_, ec);
  }
}

void StagingFile::Commit() {
  std::error_code ec;
  fs::rename(staging_, final_, ec);
  MJNAV_CHECK(!ec, final_.string() << ": cannot move into place: " << ec.message());
  committed_ = true;
}

int RemoveStaleStaging(const fs::path& dir) {
  int removed = 0;
  std::error_code ec;
  const std::string marker = ".partial.tmp-";
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    size_t at = name.rfind(marker);
    if (at == std::string::npos) continue;
    const std::string digits = name.substr(at + marker.size());
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;  // not a name we write
    const pid_t pid = pid_t(std::stol(digits));
    // kill(pid, 0) probes without signalling: ESRCH means no such process.
    const bool alive = pid != ::getpid() && (::kill(pid, 0) == 0 || errno == EPERM);
    if (alive) continue;
    fs::remove_all(entry.path(), ec);
    ++removed;
  }
  return removed;
}

bool IsSameOrInside(const fs::path& path, const fs::path& dir) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  const fs::path d = fs::weakly_canonical(dir, ec);
  if (ec) return false;
  auto pi = p.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++pi) {
    if (di->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *di) return false;
  }
  return true;
}

}  // namespace mjnav
