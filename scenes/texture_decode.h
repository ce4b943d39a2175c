#pragma once
// Texture images of imported models: decoded (JPEG, PNG, BMP, TGA, GIF) and shrunk to what
// 64 to 256 pixel views can show.

#include <filesystem>
#include <string>

#include "scenes/mesh.h"

namespace mjnav::scenes {

/// Longest side a model's texture keeps, pixels.
inline constexpr int kMaxTextureSide = 128;

/// Decodes `bytes` and shrinks the image (keeping its aspect) so neither side exceeds
/// `max_side`; an empty image when the bytes are not an image stb_image reads or when their
/// header claims a side over kMaxImageSide (checked before decoding).
TextureImage DecodeTexture(const std::string& bytes, int max_side = kMaxTextureSide);

/// Writes the image as PNG (atomically), which MuJoCo 2.2 reads.
void WriteTexturePng(const TextureImage& image, const std::filesystem::path& file);

}  // namespace mjnav::scenes
