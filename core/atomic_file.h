#pragma once
// Writes that never leave a half-written file or folder that looks valid.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mjnav {

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view bytes);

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
  void Keep() { keep_ = true; }

 private:
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> created_;  ///< deepest last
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
  bool committed_ = false;
};

/// Removes what interrupted runs left in `dir`: staging files and folders (never complete)
/// whose writer process is no longer alive (or is this process). Returns how many were removed.
int RemoveStaleStaging(const std::filesystem::path& dir);

/// True when `path` is `dir` or lies inside it (after resolving links and "..").
bool IsSameOrInside(const std::filesystem::path& path, const std::filesystem::path& dir);

}  // namespace mjnav
