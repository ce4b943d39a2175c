// Textures of imported models (scenes::DecodeTexture): any bytes give an empty image or one
// shrunk to the texture limit, and a header's claimed size is never decoded past 8192 px.

#include "fuzz_support.h"
#include "scenes/texture_decode.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const mjnav::scenes::TextureImage image = mjnav::scenes::DecodeTexture(mjnav::fuzz::Text(data, size));
  if (image.empty()) return 0;
  mjnav::fuzz::Require(image.width >= 1 && image.height >= 1 && image.width <= mjnav::scenes::kMaxTextureSide &&
                           image.height <= mjnav::scenes::kMaxTextureSide,
                       "a decoded texture is within the texture limit");
  mjnav::fuzz::Require(image.rgb.size() == size_t(image.width) * image.height * 3, "its pixels match its size");
  return 0;
}
