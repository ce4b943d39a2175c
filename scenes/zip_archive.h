#pragma once
// Read-only access to a zip archive (a Sweet Home 3D .sh3f) through libzip, with the
// path checks that keep a hostile archive from reaching outside itself.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

struct zip;

namespace mjnav::scenes {

/// Normalises a path inside an archive. Sweet Home 3D writes model paths from the archive
/// root ("/scopia/bed1/bed1.obj"), so one leading '/' means the root; anything that could
/// leave the archive ("..", "//", a drive letter, a backslash, a URL) is refused.
/// `context` prefixes the error ("Scopia.sh3f: model#3").
std::string SafeArchivePath(const std::string& path, const std::string& context);

class ZipArchive {
 public:
  /// Opens and checks the archive; a truncated or corrupt file, or an entry whose name is
  /// absolute or contains "..", is refused with an error naming the file.
  explicit ZipArchive(const std::filesystem::path& path);
  ~ZipArchive();
  ZipArchive(const ZipArchive&) = delete;
  ZipArchive& operator=(const ZipArchive&) = delete;

  const std::filesystem::path& path() const { return path_; }
  bool Has(const std::string& entry) const;
  /// Size of an entry once uncompressed, or -1 if absent.
  long long EntrySize(const std::string& entry) const;
  /// Reads a whole entry; refuses entries larger than `max_bytes`.
  std::string Read(const std::string& entry, size_t max_bytes = 256u << 20) const;

 private:
  std::filesystem::path path_;
  zip* zip_ = nullptr;
};

}  // namespace mjnav::scenes
