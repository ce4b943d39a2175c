#pragma once
// Writes that never leave a half-written file or folder that looks valid.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/interrupt.h"

namespace mjnav {

/// Writes `bytes` to `path` through a temporary file in the same folder (created anew, never
/// through a link) and a rename; `path` must be absent or a regular file (CheckReplaceable).
void WriteFileAtomic(const std::filesystem::path& path, std::string_view bytes);

/// Fails ("PATH: exists and is a symbolic link; ...") when `path` exists and is anything but a
/// regular file: a link, a device, a FIFO or a folder is never replaced by an output (as root,
/// `--out /dev/full` would replace the device node). WriteFileAtomic and StagingFile check it.
void CheckReplaceable(const std::filesystem::path& path);

/// Fails when a part of `path` below `root` (which the user gave) is a symbolic link, or when
/// `path` is not inside `root`: what mjnav writes or removes inside an output folder (a study's
/// job folders) is never reached through a link that leads out of it.
void CheckNoLinkBelow(const std::filesystem::path& root, const std::filesystem::path& path);

/// Creates the folder `dir` (its parent must exist) or checks that it is one: a symbolic link
/// or a file there fails.
void EnsureRealDir(const std::filesystem::path& dir);

/// Refuses, unless `force`, to write where earlier results would be replaced: `path` is a
/// folder holding anything, or a file. The error names `flag`, the path and what is there, and
/// says to pass --force (or `instead`, e.g. "--resume to keep what is complete").
void RefuseToReplace(const std::filesystem::path& path, const std::string& flag, bool force,
                     const std::string& instead = "");

/// Reads a whole file; the error names the file.
std::string ReadFile(const std::filesystem::path& path);

/// Creates `dir` (and its parents) and checks that files can be written in it.
/// `what` names the flag or field in the error, e.g. "--out".
void EnsureWritableDir(const std::filesystem::path& dir, const std::string& what);

/// An output folder (a command's --out): created with its parents when missing and checked
/// writable. Destroyed without Keep() (the command failed), it removes again the folders it
/// created, if they are still empty, so a refused input leaves the file system as it was.
class OutputDir {
 public:
  OutputDir(std::filesystem::path dir, const std::string& what);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  /// The job succeeded: keep the folder.
  void Keep() {
    keep_ = true;
    registrations_.clear();
  }

 private:
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> created_;  ///< deepest last
  std::vector<std::unique_ptr<TemporaryRegistration>> registrations_;  ///< so Ctrl-C removes them too
  bool keep_ = false;
};

/// A folder built under a temporary name beside its final place and renamed into place by
/// Commit(); destroyed without Commit() it is removed, so an interrupted job leaves nothing
/// that looks complete.
class StagingDir {
 public:
  explicit StagingDir(std::filesystem::path final_path);
  ~StagingDir();
  StagingDir(const StagingDir&) = delete;
  StagingDir& operator=(const StagingDir&) = delete;

  /// Where to write the files while staging.
  const std::filesystem::path& path() const { return staging_; }
  /// Replaces `final_path` (if present) by the staged folder.
  void Commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  std::optional<TemporaryRegistration> registration_;  ///< removed on Ctrl-C too (core/interrupt.h)
  bool committed_ = false;
};

/// A file written under a temporary name beside its final place ("NAME.partial.tmp-PID") and
/// renamed into place by Commit(); destroyed without Commit() it is removed.
class StagingFile {
 public:
  explicit StagingFile(std::filesystem::path final_path);
  ~StagingFile();
  StagingFile(const StagingFile&) = delete;
  StagingFile& operator=(const StagingFile&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& final_path() const { return final_; }
  /// Renames the staged file over `final_path`.
  void Commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  std::optional<TemporaryRegistration> registration_;  ///< removed on Ctrl-C too (core/interrupt.h)
  bool committed_ = false;
};

/// Removes what interrupted runs left in `dir`: staging files and folders (never complete)
/// whose writer process is no longer alive (or is this process). Returns how many were removed.
int RemoveStaleStaging(const std::filesystem::path& dir);

/// True when `path` is `dir` or lies inside it (after resolving links and "..").
bool IsSameOrInside(const std::filesystem::path& path, const std::filesystem::path& dir);

}  // namespace mjnav
