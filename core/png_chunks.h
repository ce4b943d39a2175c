#pragma once
// PNG files whose chunk layout stb_image mishandles: an empty IDAT chunk makes it memcpy from a
// null buffer (undefined behaviour UBSan reports; found by fuzz_texture). Checked before stb
// sees the bytes, by the texture decoder and the dataset image readers.

#include <string>

namespace mjnav {

/// "" when `bytes` is not a PNG or its chunks are fine for stb_image, else what is wrong
/// ("an empty IDAT chunk").
std::string PngChunkProblem(const std::string& bytes);

}  // namespace mjnav
