#include "scenes/surface_textures.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace mjnav::scenes {
namespace {

constexpr int kSize = 128;

// Value noise with `cells` lattice cells across the image, wrapping at the edges.
class PeriodicNoise {
 public:
  PeriodicNoise(int cells, uint64_t seed) : cells_(cells), values_(size_t(cells) * cells) {
    Rng rng = ChildRng(seed, static_cast<uint64_t>(cells));
    for (double& v : values_) v = Uniform01(rng);
  }
  /// x, y in pixels of the kSize image; returns [0, 1].
  double At(double x, double y) const {
    const double u = x * cells_ / kSize, v = y * cells_ / kSize;
    const int i = int(std::floor(u)), j = int(std::floor(v));
    const double fu = Smooth(u - i), fv = Smooth(v - j);
    auto val = [&](int a, int b) {
      a = ((a % cells_) + cells_) % cells_;
      b = ((b % cells_) + cells_) % cells_;
      return values_[size_t(b) * cells_ + a];
    };
    const double top = val(i, j) * (1 - fu) + val(i + 1, j) * fu;
    const double bottom = val(i, j + 1) * (1 - fu) + val(i + 1, j + 1) * fu;
    return top * (1 - fv) + bottom * fv;
  }

 private:
  static double Smooth(double t) { return t * t * (3 - 2 * t); }
  int cells_;
  std::vector<double> values_;
};

uint8_t Byte(double v) { return static_cast<uint8_t>(std::clamp(std::lround(v * 255.0), 0L, 255L)); }
Rgb Grey(double v) { return {Byte(v), Byte(v), Byte(v)}; }
Rgb Mix(double r, double g, double b) { return {Byte(r), Byte(g), Byte(b)}; }

// Planks 1/8 of the image wide along x, their ends staggered, grain stretched along them.
Canvas Wood() {
  Canvas c(kSize, kSize);
  const int planks = 8, plank = kSize / planks;  // planks divides kSize: every row has a plank
  PeriodicNoise grain(32, 11), blotch(8, 12);
  Rng rng = ChildRng(13, 0);
  std::vector<double> shade(planks * 2), offset(planks);
  for (double& s : shade) s = Uniform(rng, -0.08, 0.08);
  for (double& o : offset) o = Uniform(rng, 0, kSize);
  for (int y = 0; y < kSize; ++y) {
    const int row = y / plank;
    for (int x = 0; x < kSize; ++x) {
      const double along = std::fmod(x + offset[row], double(kSize));
      const int piece = along < kSize / 2 ? 0 : 1;  // two planks end to end per row
      double v = 0.82 + shade[row * 2 + piece];
      // Grain: fine stripes along the plank, broken up by slow noise.
      v += 0.07 * std::sin(0.9 * y + 6.0 * grain.At(x * 0.25, y * 4.0)) - 0.04 * blotch.At(x, y);
      const bool seam = y % plank == 0 || std::fmod(along, kSize / 2.0) < 1.0;
      if (seam) v *= 0.62;
      c.SetPixel(x, y, Grey(v));
    }
  }
  return c;
}

// 4 x 4 square tiles with grout lines and a little variation per tile.
Canvas Tiles() {
  Canvas c(kSize, kSize);
  const int tiles = 4, tile = kSize / tiles;
  PeriodicNoise speckle(64, 21);
  Rng rng = ChildRng(22, 0);
  std::vector<double> shade(tiles * tiles);
  for (double& s : shade) s = Uniform(rng, -0.04, 0.04);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const int tx = x / tile, ty = y / tile;
      double v = 0.93 + shade[ty * tiles + tx] + 0.04 * (speckle.At(x, y) - 0.5);
      const int gx = x % tile, gy = y % tile;
      if (gx < 2 || gy < 2) v = 0.6;
      c.SetPixel(x, y, Grey(v));
    }
  return c;
}

// Plaster: faint low-frequency mottling and a fine grain.
Canvas Plaster() {
  Canvas c(kSize, kSize);
  PeriodicNoise slow(4, 31), mid(16, 32), fine(64, 33);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      double v = 0.9 + 0.05 * (slow.At(x, y) - 0.5) + 0.04 * (mid.At(x, y) - 0.5) +
                 0.03 * (fine.At(x, y) - 0.5);
      c.SetPixel(x, y, Grey(v));
    }
  return c;
}

// What a window shows: sky fading to the horizon over a band of trees and a lawn. The image
// maps to the backdrop behind one window, top row up.
Canvas Outside() {
  Canvas c(kSize, kSize);
  PeriodicNoise crowns(12, 41), leaves(48, 42);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double h = 1.0 - double(y) / (kSize - 1);  // 1 at the top
      const double treeline = 0.38 + 0.22 * crowns.At(x, 0.0);
      Rgb p;
      if (h > treeline) {
        const double t = (h - treeline) / (1 - treeline);
        p = Mix(0.78 - 0.25 * t, 0.86 - 0.16 * t, 0.97);
      } else if (h > 0.25) {
        const double l = 0.75 + 0.5 * leaves.At(x, y);
        p = Mix(0.30 * l, 0.52 * l, 0.26 * l);
      } else {
        const double l = 0.85 + 0.3 * leaves.At(x * 2.0, y);
        p = Mix(0.45 * l, 0.68 * l, 0.32 * l);
      }
      c.SetPixel(x, y, p);
    }
  return c;
}

}  // namespace

const std::vector<SurfaceTexture>& SurfaceTextures() {
  static const std::vector<SurfaceTexture> kTextures = {
      {Surface::kWood, "wood", 1.2},
      {Surface::kTiles, "tiles", 1.2},
      {Surface::kPlaster, "plaster", 1.5},
      {Surface::kOutside, "outside", 1.0},
  };
  return kTextures;
}

const SurfaceTexture& SurfaceTextureOf(Surface surface) {
  for (const SurfaceTexture& t : SurfaceTextures())
    if (t.surface == surface) return t;
  return SurfaceTextures().front();
}

Canvas DrawSurfaceTexture(Surface surface) {
  switch (surface) {
    case Surface::kWood: return Wood();
    case Surface::kTiles: return Tiles();
    case Surface::kOutside: return Outside();
    case Surface::kPlaster: break;
  }
  return Plaster();
}

}  // namespace mjnav::scenes
