#include "core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#include "core/error.h"
#include "core/text_sinks.h"

namespace fs = std::filesystem;

namespace mjnav {
namespace {

std::string UniqueSuffix() { return ".tmp-" + std::to_string(::getpid()); }

const char* KindOfFile(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory: return "a folder";
    case fs::file_type::symlink: return "a symbolic link";
    case fs::file_type::block: return "a block device";
    case fs::file_type::character: return "a character device";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

}  // namespace

void CheckReplaceable(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (ec || st.type() == fs::file_type::not_found || st.type() == fs::file_type::regular) return;
  MJNAV_FAIL(path.string() << ": exists and is " << KindOfFile(st.type())
                           << "; mjnav writes only regular files and does not replace it (remove it or choose another name)");
}

void CheckNoLinkBelow(const fs::path& root, const fs::path& path) {
  fs::path at = root;
  for (const fs::path& part : path.lexically_relative(root)) {
    MJNAV_CHECK(part != "..", path.string() << ": is not inside " << root.string());
    if (part.empty() || part == ".") continue;
    at /= part;
    std::error_code ec;
    MJNAV_CHECK(!fs::is_symlink(fs::symlink_status(at, ec)),
                at.string() << ": is a symbolic link inside " << root.string()
                            << "; mjnav does not write or delete through links in its output (remove the link)");
  }
}

void EnsureRealDir(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (st.type() == fs::file_type::not_found) {
    fs::create_directory(dir, ec);
    MJNAV_CHECK(!ec, dir.string() << ": cannot create directory: " << ec.message());
    return;
  }
  MJNAV_CHECK(st.type() == fs::file_type::directory,
              dir.string() << ": exists and is " << KindOfFile(st.type())
                           << ", expected a folder (mjnav does not write through links in its output)");
}

void WriteFileAtomic(const fs::path& path, std::string_view bytes) {
  CheckReplaceable(path);
  fs::path temp = path;
  temp += UniqueSuffix();
  const TemporaryRegistration registration(temp);  // removed on Ctrl-C too
  {
    // The temporary name is ours (the pid): whatever holds it is left from a dead process of
    // that pid, or was put there; removed (a link itself, not what it points to) and created
    // anew, never followed.
    ::unlink(temp.c_str());
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    std::FILE* f = fd < 0 ? nullptr : ::fdopen(fd, "wb");
    if (f == nullptr) {
      const int error = errno;
      if (fd >= 0) ::close(fd);
      throw WriteError(path.string() + ": cannot write: " + std::strerror(error));
    }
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

void RefuseToReplace(const fs::path& path, const std::string& flag, bool force, const std::string& instead) {
  std::error_code ec;
  if (force || !fs::exists(fs::symlink_status(path, ec))) return;
  std::string what;
  if (fs::is_directory(path, ec)) {
    if (fs::is_empty(path, ec)) return;
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(path, ec)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    for (size_t k = 0; k < names.size() && k < 3; ++k) what += (k ? ", " : "") + PrintableText(names[k]);
    if (names.size() > 3) what += " and " + std::to_string(names.size() - 3) + " more";
    what = "holds " + what;
  } else {
    what = "exists";
  }
  MJNAV_FAIL(flag << " " << PrintableText(path.string()) << ": " << what << " (earlier results?); pass --force to replace "
                  << "them" << (instead.empty() ? "" : ", " + instead) << ", or choose another " << flag);
}

OutputDir::OutputDir(fs::path dir, const std::string& what) : dir_(std::move(dir)) {
  std::error_code ec;
  for (fs::path p = fs::absolute(dir_, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_.insert(created_.begin(), p);
    if (p == p.parent_path()) break;
  }
  EnsureWritableDir(dir_, what);
  for (const fs::path& p : created_) registrations_.push_back(std::make_unique<TemporaryRegistration>(p, true));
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
  registration_.emplace(staging_);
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
  registration_.reset();
}

StagingFile::StagingFile(fs::path final_path) : final_(std::move(final_path)) {
  staging_ = final_;
  staging_ += ".partial" + UniqueSuffix();
  std::error_code ec;
  fs::remove(staging_, ec);
  registration_.emplace(staging_);
}

StagingFile::~StagingFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(staging_, ec);
  }
}

void StagingFile::Commit() {
  CheckReplaceable(final_);
  std::error_code ec;
  fs::rename(staging_, final_, ec);
  MJNAV_CHECK(!ec, final_.string() << ": cannot move into place: " << ec.message());
  committed_ = true;
  registration_.reset();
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
