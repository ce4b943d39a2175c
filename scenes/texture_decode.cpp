#include "scenes/texture_decode.h"

#include <algorithm>
#include <climits>
#include <memory>

#include "core/canvas.h"
#include "core/limits.h"
#include "core/png_chunks.h"

// Private copies: dataset/ compiles its own stb_image for its image files.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#define STBI_ONLY_JPEG
#define STBI_ONLY_PNG
#define STBI_ONLY_BMP
#define STBI_ONLY_TGA
#define STBI_ONLY_GIF
#include <stb/stb_image.h>
#define STB_IMAGE_RESIZE_STATIC
#define STB_IMAGE_RESIZE_IMPLEMENTATION
#include <stb/stb_image_resize.h>

namespace mjnav::scenes {

TextureImage DecodeTexture(const std::string& bytes, int max_side) {
  TextureImage out;
  if (bytes.empty() || bytes.size() > size_t(INT_MAX)) return out;
  int w = 0, h = 0, channels = 0;
  // The size the header claims, before anything is allocated for it: a few bytes of JPEG
  // header can claim 18900 x 18900 pixels (1 GB decoded).
  if (!PngChunkProblem(bytes).empty()) return out;
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  if (!stbi_info_from_memory(data, int(bytes.size()), &w, &h, &channels) || w <= 0 || h <= 0 ||
      w > kMaxImageSide || h > kMaxImageSide)
    return out;
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()), &w,
                            &h, &channels, 3),
      stbi_image_free);
  if (!pixels || w <= 0 || h <= 0) return out;
  const double shrink = std::min(1.0, double(max_side) / std::max(w, h));
  out.width = std::max(1, int(w * shrink + 0.5));
  out.height = std::max(1, int(h * shrink + 0.5));
  out.rgb.resize(size_t(out.width) * out.height * 3);
  if (out.width == w && out.height == h) {
    std::copy_n(pixels.get(), out.rgb.size(), out.rgb.begin());
  } else if (!stbir_resize_uint8(pixels.get(), w, h, 0, out.rgb.data(), out.width, out.height, 0, 3)) {
    return TextureImage{};
  }
  return out;
}

void WriteTexturePng(const TextureImage& image, const std::filesystem::path& file) {
  Canvas canvas(image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = &image.rgb[(size_t(y) * image.width + x) * 3];
      canvas.SetPixel(x, y, {p[0], p[1], p[2]});
    }
  canvas.WritePng(file);
}

}  // namespace mjnav::scenes
