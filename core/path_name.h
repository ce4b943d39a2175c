#pragma once
// Names read from input files (a dataset's scene name, an image name in annotations.json) that
// become parts of paths: each is checked here, so no input can make mjnav read or write outside
// the folder it was given.

#include <filesystem>
#include <string>

namespace mjnav {

/// Longest file name accepted from an input (ext4 and most file systems allow 255 bytes).
constexpr size_t kMaxFileNameBytes = 200;

/// Fails ("WHAT: 'NAME' is not a plain file name: ...") unless `name` is one plain path
/// component: not empty, not "." or "..", no '/', '\\' or control characters, at most
/// kMaxFileNameBytes bytes. `what` names the file and field it came from.
void CheckFileName(const std::string& name, const std::string& what);

/// `dir / name` after CheckFileName(name, what).
std::filesystem::path JoinFileName(const std::filesystem::path& dir, const std::string& name,
                                   const std::string& what);

}  // namespace mjnav
