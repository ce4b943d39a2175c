#pragma once
// Helpers shared by the scenes tests: fresh temporary folders and hand-made zip archives.

#include <zip.h>

#include <filesystem>
#include <map>
#include <string>

#include <mujoco/mujoco.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mjnav::testing {

inline std::filesystem::path FreshDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("mjnav_scenes_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes a zip archive with the given entries (name -> bytes), names taken verbatim.
inline void MakeZip(const std::filesystem::path& path, const std::map<std::string, std::string>& entries) {
  std::filesystem::remove(path);
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (!z) throw Error("cannot create test zip");
  for (const auto& [name, bytes] : entries) {
    zip_source_t* src = zip_source_buffer(z, bytes.data(), bytes.size(), 0);
    zip_file_add(z, name.c_str(), src, ZIP_FL_OVERWRITE | ZIP_FL_ENC_RAW);
  }
  if (zip_close(z) != 0) throw Error("cannot write test zip");
}

/// MuJoCo errors become exceptions in tests too (the default handler exits).
struct ThrowingMujocoErrors {
  ThrowingMujocoErrors() {
    mju_user_error = [](const char* msg) { throw Error(std::string("MuJoCo: ") + msg); };
  }
};

}  // namespace mjnav::testing
