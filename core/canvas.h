#pragma once
// A small RGB raster for pictures (maps, trajectories): shapes, text, PNG output.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace mjnav {

using Rgb = std::array<uint8_t, 3>;

class Canvas {
 public:
  Canvas(int width, int height, Rgb background = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  Rgb At(int x, int y) const;
  const std::vector<uint8_t>& pixels() const { return pixels_; }

  /// Pixel coordinates: x to the right, y down, top-left pixel at (0, 0).
  void SetPixel(int x, int y, Rgb color);
  void FillRect(double x0, double y0, double x1, double y1, Rgb color);
  /// Fills a simple polygon (even-odd rule) given in pixel coordinates.
  void FillPolygon(const std::vector<Eigen::Vector2d>& points, Rgb color);
  void Line(Eigen::Vector2d a, Eigen::Vector2d b, double thickness, Rgb color);
  void FillCircle(Eigen::Vector2d center, double radius, Rgb color);
  /// Draws text with its top-left corner at (x, y); `scale` multiplies the 7-pixel font.
  void Text(double x, double y, const std::string& text, Rgb color, int scale = 1);
  /// Width in pixels that Text would use.
  static int TextWidth(const std::string& text, int scale = 1);

  /// The image as PNG bytes.
  std::string EncodePng() const;
  /// Encodes as PNG and writes atomically.
  void WritePng(const std::filesystem::path& path) const;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<uint8_t> pixels_;
};

}  // namespace mjnav
