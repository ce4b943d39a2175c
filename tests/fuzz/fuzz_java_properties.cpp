// Java .properties (scenes::ParseJavaProperties, Sweet Home 3D catalogs): keys and values come
// back as valid UTF-8 (they end up in scene.json), and names go through the category rules.

#include "fuzz_support.h"
#include "scenes/category.h"
#include "scenes/java_properties.h"

namespace {

bool ValidUtf8(const std::string& s) {
  size_t k = 0;
  while (k < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[k]);
    size_t more = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : 9;
    if (more == 9 || k + more >= s.size() + (more == 0 ? 1 : 0)) return false;
    uint32_t cp = more == 0 ? c : more == 1 ? (c & 0x1F) : more == 2 ? (c & 0x0F) : (c & 0x07);
    for (size_t m = 1; m <= more; ++m) {
      const unsigned char d = static_cast<unsigned char>(s[k + m]);
      if ((d >> 6) != 0x2) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    const uint32_t min[] = {0, 0x80, 0x800, 0x10000};
    if (cp < min[more] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    k += more + 1;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  mjnav::fuzz::ReadOrRefuse([&] {
    int names = 0;  // the category rules are regular expressions: a few names per input
    for (const auto& [key, value] : mjnav::scenes::ParseJavaProperties(mjnav::fuzz::Text(data, size))) {
      mjnav::fuzz::Require(ValidUtf8(key) && ValidUtf8(value), "keys and values are UTF-8");
      if (key.rfind("name#", 0) == 0 && value.size() <= 200 && ++names <= 4)
        mjnav::scenes::MapSweetHomeCategory(value, "", false);
    }
  });
  return 0;
}
