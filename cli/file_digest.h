#pragma once
// SHA-256 of a file (OpenSSL's libcrypto), for the records a run keeps of the models it ran:
// the digest `sha256sum` prints, so a reader can check which file gave a table.

#include <filesystem>
#include <string>

namespace mjnav::cli {

/// 64 lowercase hex digits; the error names the file.
std::string FileSha256(const std::filesystem::path& file);

}  // namespace mjnav::cli
