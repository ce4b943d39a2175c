#include "core/canvas.h"

#include <algorithm>
#include <cmath>

#include <stb/stb_easy_font.h>
#include <stb/stb_image_write.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mjnav {

Canvas::Canvas(int width, int height, Rgb background) : width_(width), height_(height) {
  MJNAV_CHECK(width > 0 && height > 0 && width <= 16384 && height <= 16384,
              "canvas size " << width << "x" << height << " is out of range");
  pixels_.resize(static_cast<size_t>(width) * height * 3);
  for (size_t k = 0; k < pixels_.size(); k += 3)
    std::copy(background.begin(), background.end(), pixels_.begin() + k);
}

Rgb Canvas::At(int x, int y) const {
  size_t k = (static_cast<size_t>(y) * width_ + x) * 3;
  return {pixels_[k], pixels_[k + 1], pixels_[k + 2]};
}

void Canvas::SetPixel(int x, int y, Rgb color) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  size_t k = (static_cast<size_t>(y) * width_ + x) * 3;
  pixels_[k] = color[0];
  pixels_[k + 1] = color[1];
  pixels_[k + 2] = color[2];
}

void Canvas::FillRect(double x0, double y0, double x1, double y1, Rgb color) {
  int ix0 = std::max(0, static_cast<int>(std::floor(std::min(x0, x1))));
  int ix1 = std::min(width_, static_cast<int>(std::ceil(std::max(x0, x1))));
  int iy0 = std::max(0, static_cast<int>(std::floor(std::min(y0, y1))));
  int iy1 = std::min(height_, static_cast<int>(std::ceil(std::max(y0, y1))));
  for (int y = iy0; y < iy1; ++y)
    for (int x = ix0; x < ix1; ++x) SetPixel(x, y, color);
}

void Canvas::FillPolygon(const std::vector<Eigen::Vector2d>& points, Rgb color) {
  if (points.size() < 3) return;
  double ymin = points[0].y(), ymax = points[0].y();
  for (const auto& p : points) {
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  int y0 = std::max(0, static_cast<int>(std::floor(ymin)));
  int y1 = std::min(height_ - 1, static_cast<int>(std::ceil(ymax)));
  std::vector<double> xs;
  for (int y = y0; y <= y1; ++y) {
    double sy = y + 0.5;
    xs.clear();
    for (size_t k = 0; k < points.size(); ++k) {
      const auto& a = points[k];
      const auto& b = points[(k + 1) % points.size()];
      if ((a.y() <= sy) != (b.y() <= sy)) xs.push_back(a.x() + (sy - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      int xa = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
      int xb = std::min(width_ - 1, static_cast<int>(std::floor(xs[k + 1] - 0.5)));
      for (int x = xa; x <= xb; ++x) SetPixel(x, y, color);
    }
  }
}

void Canvas::Line(Eigen::Vector2d a, Eigen::Vector2d b, double thickness, Rgb color) {
  Eigen::Vector2d d = b - a;
  double len = d.norm();
  if (len < 1e-9) {
    FillCircle(a, thickness / 2, color);
    return;
  }
  Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()) / len * (thickness / 2);
  FillPolygon({a + n, b + n, b - n, a - n}, color);
}

void Canvas::FillCircle(Eigen::Vector2d c, double r, Rgb color) {
  int x0 = static_cast<int>(std::floor(c.x() - r)), x1 = static_cast<int>(std::ceil(c.x() + r));
  int y0 = static_cast<int>(std::floor(c.y() - r)), y1 = static_cast<int>(std::ceil(c.y() + r));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      double dx = x + 0.5 - c.x(), dy = y + 0.5 - c.y();
      if (dx * dx + dy * dy <= r * r) SetPixel(x, y, color);
    }
}

void Canvas::Text(double x, double y, const std::string& text, Rgb color, int scale) {
  // stb_easy_font emits quads (4 vertices of 16 bytes each: x, y, z, rgba).
  // ~270 bytes a character on average (stb), some (X, k, W) far more: room for the most.
  std::vector<char> buffer(text.size() * 1536 + 64);
  int quads = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), nullptr, buffer.data(),
                                  static_cast<int>(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    const float* v = reinterpret_cast<const float*>(buffer.data() + q * 64);
    float qx0 = v[0], qy0 = v[1], qx1 = v[8], qy1 = v[9];
    FillRect(x + qx0 * scale, y + qy0 * scale, x + qx1 * scale, y + qy1 * scale, color);
  }
}

int Canvas::TextWidth(const std::string& text, int scale) {
  return stb_easy_font_width(const_cast<char*>(text.c_str())) * scale;
}

std::string Canvas::EncodePng() const {
  std::string png;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
  };
  int ok = stbi_write_png_to_func(append, &png, width_, height_, 3, pixels_.data(), width_ * 3);
  MJNAV_CHECK(ok != 0, "PNG encoding of a " << width_ << "x" << height_ << " image failed");
  return png;
}

void Canvas::WritePng(const std::filesystem::path& path) const { WriteFileAtomic(path, EncodePng()); }

}  // namespace mjnav
