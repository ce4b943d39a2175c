#include "core/path_name.h"

#include "core/error.h"

namespace mjnav {

void CheckFileName(const std::string& name, const std::string& what) {
  auto fail = [&](const char* why) {
    std::string shown = name.size() > 60 ? name.substr(0, 60) + "..." : name;
    for (char& c : shown)
      if (static_cast<unsigned char>(c) < 0x20) c = '?';
    MJNAV_FAIL(what << ": '" << shown << "' is not a plain file name: " << why);
  };
  if (name.empty()) fail("empty");
  if (name == "." || name == "..") fail("it names a folder");
  if (name.size() > kMaxFileNameBytes) fail("longer than 200 bytes");
  for (char c : name) {
    if (c == '/' || c == '\\') fail("it has a path separator");
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) fail("it has a control character");
  }
}

std::filesystem::path JoinFileName(const std::filesystem::path& dir, const std::string& name,
                                   const std::string& what) {
  CheckFileName(name, what);
  return dir / name;
}

}  // namespace mjnav
