#include "scenes/zip_archive.h"

#include <zip.h>

#include "core/error.h"

namespace mjnav::scenes {

std::string SafeArchivePath(const std::string& path, const std::string& context) {
  std::string p = path;
  if (!p.empty() && p[0] == '/') p.erase(0, 1);
  auto refuse = [&](const char* why) {
    MJNAV_FAIL(context << ": path '" << path << "' " << why);
  };
  if (p.empty()) refuse("is empty");
  if (p[0] == '/') refuse("is absolute");
  if (p.find('\\') != std::string::npos) refuse("contains a backslash");
  if (p.find(':') != std::string::npos) refuse("names a drive or URL");
  size_t start = 0;
  while (start <= p.size()) {
    size_t end = p.find('/', start);
    if (end == std::string::npos) end = p.size();
    std::string part = p.substr(start, end - start);
    if (part == "..") refuse("escapes the archive (contains '..')");
    if (part.empty() && end != p.size()) refuse("contains an empty component");
    start = end + 1;
  }
  return p;
}

ZipArchive::ZipArchive(const std::filesystem::path& path) : path_(path) {
  int err = 0;
  zip_ = zip_open(path.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &err);
  if (zip_ == nullptr) {
    zip_error_t error;
    zip_error_init_with_code(&error, err);
    std::string message = zip_error_strerror(&error);
    zip_error_fini(&error);
    MJNAV_FAIL(path.string() << ": not a readable zip archive (truncated or corrupt?): "
                             << message);
  }
  zip_int64_t n = zip_get_num_entries(zip_, 0);
  for (zip_int64_t k = 0; k < n; ++k) {
    const char* name = zip_get_name(zip_, k, 0);
    std::string entry = name ? name : "";
    try {
      if (!entry.empty() && entry[0] == '/') MJNAV_FAIL("is absolute");
      SafeArchivePath(entry, "");
    } catch (const Error&) {
      zip_close(zip_);
      zip_ = nullptr;
      MJNAV_FAIL(path.string() << ": entry '" << entry
                               << "' is absolute or escapes the archive; refusing the archive");
    }
  }
}

ZipArchive::~ZipArchive() {
  if (zip_) zip_discard(zip_);
}

bool ZipArchive::Has(const std::string& entry) const { return EntrySize(entry) >= 0; }

long long ZipArchive::EntrySize(const std::string& entry) const {
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat(zip_, entry.c_str(), 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE)) return -1;
  return static_cast<long long>(st.size);
}

std::string ZipArchive::Read(const std::string& entry, size_t max_bytes) const {
  long long size = EntrySize(entry);
  MJNAV_CHECK(size >= 0, path_.string() << ": entry '" << entry << "' is missing");
  MJNAV_CHECK(static_cast<size_t>(size) <= max_bytes,
              path_.string() << ": entry '" << entry << "' is " << size
                             << " bytes, over the limit of " << max_bytes);
  zip_file_t* file = zip_fopen(zip_, entry.c_str(), 0);
  MJNAV_CHECK(file != nullptr, path_.string() << ": entry '" << entry
                                              << "' cannot be opened: " << zip_strerror(zip_));
  std::string bytes(static_cast<size_t>(size), '\0');
  zip_int64_t got = zip_fread(file, bytes.data(), bytes.size());
  zip_fclose(file);
  MJNAV_CHECK(got == size, path_.string() << ": entry '" << entry
                                          << "' is truncated or corrupt (read " << got << " of "
                                          << size << " bytes)");
  return bytes;
}

}  // namespace mjnav::scenes
