#include "dataset/image_io.h"

#include <png.h>
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <climits>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/png_chunks.h"

namespace mjnav::dataset {

namespace {

const stbi_uc* Data(const std::string& bytes) { return reinterpret_cast<const stbi_uc*>(bytes.data()); }

void Append(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
}

/// Largest image file read (an 8192 x 8192 RGBA image of 16-bit channels, stored raw).
constexpr uintmax_t kMaxImageFileBytes = uintmax_t(512) << 20;

// The file's bytes, read once: refused when it is larger than any image we read, when its
// header claims a size beyond kMaxImageSide, or when it is a PNG stb_image mishandles.
std::string ReadCheckedImage(const std::filesystem::path& path) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  MJNAV_CHECK(ec || size <= kMaxImageFileBytes,
              path.string() << ": " << size << " bytes, more than an image of " << kMaxImageSide << " px a side needs");
  const std::string bytes = ReadFile(path);
  const std::string problem = PngChunkProblem(bytes);
  MJNAV_CHECK(problem.empty(), path.string() << ": a PNG with " << problem << " (not read)");
  int width = 0, height = 0, channels = 0;
  MJNAV_CHECK(bytes.size() <= size_t(INT_MAX) &&
                  stbi_info_from_memory(Data(bytes), int(bytes.size()), &width, &height, &channels),
              path.string() << ": cannot read image: " << stbi_failure_reason());
  MJNAV_CHECK(width > 0 && height > 0 && width <= kMaxImageSide && height <= kMaxImageSide,
              path.string() << ": image is " << width << " x " << height << " px; at most "
                            << kMaxImageSide << " px a side are read");
  return bytes;
}

}  // namespace

void WriteRgbJpeg(const std::filesystem::path& path, int width, int height, const uint8_t* rgb,
                  int quality) {
  std::string bytes;
  MJNAV_CHECK(stbi_write_jpg_to_func(Append, &bytes, width, height, 3, rgb, quality),
              path.string() << ": JPEG encoding failed");
  WriteFileAtomic(path, bytes);
}

void WriteGray16Png(const std::filesystem::path& path, int width, int height,
                    const uint16_t* values) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = png_uint_32(width);
  image.height = png_uint_32(height);
  image.format = PNG_FORMAT_LINEAR_Y;
  png_alloc_size_t size = 0;
  MJNAV_CHECK(png_image_write_to_memory(&image, nullptr, &size, 0, values, 0, nullptr),
              path.string() << ": PNG encoding failed: " << image.message);
  std::string bytes(size, '\0');
  MJNAV_CHECK(png_image_write_to_memory(&image, bytes.data(), &size, 0, values, 0, nullptr),
              path.string() << ": PNG encoding failed: " << image.message);
  bytes.resize(size);
  WriteFileAtomic(path, bytes);
}

Image8 ReadRgb(const std::filesystem::path& path) {
  const std::string bytes = ReadCheckedImage(path);
  Image8 out;
  int channels = 0;
  unsigned char* p = stbi_load_from_memory(Data(bytes), int(bytes.size()), &out.width, &out.height, &channels, 3);
  MJNAV_CHECK(p != nullptr, path.string() << ": cannot read image: " << stbi_failure_reason());
  out.rgb.assign(p, p + size_t(out.width) * out.height * 3);
  stbi_image_free(p);
  return out;
}

Image16 ReadGray16(const std::filesystem::path& path) {
  const std::string bytes = ReadCheckedImage(path);
  Image16 out;
  int channels = 0;
  stbi_us* p = stbi_load_16_from_memory(Data(bytes), int(bytes.size()), &out.width, &out.height, &channels, 1);
  MJNAV_CHECK(p != nullptr, path.string() << ": cannot read 16-bit image: " << stbi_failure_reason());
  out.values.assign(p, p + size_t(out.width) * out.height);
  stbi_image_free(p);
  return out;
}

}  // namespace mjnav::dataset
