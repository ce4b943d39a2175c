#include "core/png_chunks.h"

#include <cstdint>

namespace mjnav {

std::string PngChunkProblem(const std::string& bytes) {
  static const std::string kSignature = "\x89PNG\r\n\x1a\n";
  if (bytes.compare(0, kSignature.size(), kSignature) != 0) return "";
  const auto u32 = [&](size_t at) {
    return uint32_t(uint8_t(bytes[at])) << 24 | uint32_t(uint8_t(bytes[at + 1])) << 16 |
           uint32_t(uint8_t(bytes[at + 2])) << 8 | uint32_t(uint8_t(bytes[at + 3]));
  };
  // Each chunk: a 4-byte length, a 4-byte type, the data and a 4-byte CRC.
  for (size_t at = kSignature.size(); at + 8 <= bytes.size();) {
    const uint32_t length = u32(at);
    const std::string type = bytes.substr(at + 4, 4);
    if (type == "IDAT" && length == 0) return "an empty IDAT chunk";
    if (type == "IEND") break;
    if (length > bytes.size() - at - 8) break;  // truncated: stb refuses it on its own
    at += 12 + size_t(length);
  }
  return "";
}

}  // namespace mjnav
