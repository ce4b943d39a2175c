#include "scenes/floor_detection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>

#include <Eigen/Geometry>

#include "core/error.h"

namespace mjnav::scenes {

namespace {

constexpr double kBin = 0.02;  // m, height resolution

}  // namespace

std::vector<FloorLevel> DetectFloorLevels(const Mesh& mesh, double headroom) {
  auto [lo, hi] = mesh.Bounds();
  const double extent = std::max<double>(hi.x() - lo.x(), hi.y() - lo.y());
  // 0.1 m cells for buildings up to 100 m, coarser beyond (at most ~1e6 cells a level), finer
  // for small rooms (at least ~256 a side).
  const double cell = std::max({0.02, std::min(0.1, extent / 256.0), extent / 1024.0});
  const long nx = long(std::ceil((hi.x() - lo.x()) / cell)) + 1;
  // Per cell, the height bins of the surfaces over its centre and whether each is horizontal (a
  // floor candidate) or sloped (a pitched roof, a ramp: it covers what is below).
  std::unordered_map<long, std::vector<std::pair<long, bool>>> at;
  for (const MeshPart& p : mesh.parts)
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
      const Eigen::Vector3d a = p.vertices[p.indices[t]].cast<double>(), b = p.vertices[p.indices[t + 1]].cast<double>(),
                            c = p.vertices[p.indices[t + 2]].cast<double>();
      const Eigen::Vector3d n = (b - a).cross(c - a);
      if (n.norm() <= 0 || std::fabs(n.z()) < 0.3 * n.norm()) continue;  // walls bound nothing above
      const bool flat = std::fabs(n.z()) >= 0.95 * n.norm();
      auto mark = [&](long key, double z) { at[key].push_back({std::lround(z / kBin), flat}); };
      // Cell centres inside the triangle (2D); a triangle smaller than a cell marks its centroid's.
      const double x0 = std::min({a.x(), b.x(), c.x()}), x1 = std::max({a.x(), b.x(), c.x()});
      const double y0 = std::min({a.y(), b.y(), c.y()}), y1 = std::max({a.y(), b.y(), c.y()});
      const long i0 = long(std::ceil((x0 - lo.x()) / cell - 0.5)), i1 = long(std::floor((x1 - lo.x()) / cell - 0.5));
      const long j0 = long(std::ceil((y0 - lo.y()) / cell - 0.5)), j1 = long(std::floor((y1 - lo.y()) / cell - 0.5));
      const double d = n.z();
      bool any = false;
      for (long j = j0; j <= j1; ++j)
        for (long i = i0; i <= i1; ++i) {
          const double px = lo.x() + (i + 0.5) * cell, py = lo.y() + (j + 0.5) * cell;
          const double w0 = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / d;
          const double w1 = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / d;
          if (w0 < 0 || w1 < 0 || w0 + w1 > 1) continue;
          mark(j * nx + i, w0 * a.z() + w1 * b.z() + (1 - w0 - w1) * c.z());
          any = true;
        }
      if (!any) {
        const Eigen::Vector3d m = (a + b + c) / 3;
        mark(long((m.y() - lo.y()) / cell) * nx + long((m.x() - lo.x()) / cell), m.z());
      }
    }
  // Area per height with headroom: the next surface above in the cell (two bins up or more:
  // a double-sided face or a finish on a slab is one surface) is at least `headroom` away.
  // "Covered" area has a surface above at all (a ceiling, a roof).
  std::map<long, double> area_at, covered_at;
  const long min_gap = std::lround(headroom / kBin);
  for (auto& [key, bins] : at) {
    std::sort(bins.begin(), bins.end());
    for (size_t k = 0; k < bins.size(); ++k) {
      if (!bins[k].second || (k > 0 && bins[k - 1] == bins[k])) continue;
      // Headroom to the next horizontal surface (sloped ones inside rooms are terrain cut by
      // the building, stairs, ramps: they do not make a floor's area unusable).
      size_t above = k + 1;
      while (above < bins.size() && (bins[above].first - bins[k].first <= 1 || !bins[above].second)) ++above;
      if (above < bins.size() && bins[above].first - bins[k].first < min_gap) continue;
      area_at[bins[k].first] += cell * cell;
      const long here = bins[k].first;
      const bool covered = std::any_of(bins.begin() + k + 1, bins.end(), [here](const auto& b) { return b.first - here > 1; });
      if (covered) covered_at[bins[k].first] += cell * cell;
    }
  }
  double best = 0, best_covered = 0;
  for (const auto& [bin, area] : area_at) best = std::max(best, area);
  for (const auto& [bin, area] : covered_at) best_covered = std::max(best_covered, area);
  // A building with ceilings or roofs: its floors are under them (not a flat roof's top, not
  // the terrain around). A mesh without (an open scan, a room without ceiling): every surface.
  const std::map<long, double>& use = best_covered >= 0.2 * best ? covered_at : area_at;
  if (&use == &covered_at) best = best_covered;
  // Heights within 10 cm are one level (at its largest bin); levels closer than the headroom
  // keep the larger.
  std::vector<FloorLevel> levels;
  for (const auto& [bin, area] : use) {
    if (area < 0.3 * best) continue;
    const double z = bin * kBin;
    if (!levels.empty() && z - levels.back().z < std::max(0.1, headroom)) {
      if (area > levels.back().area) levels.back() = {z, area};
      continue;
    }
    levels.push_back({z, area});
  }
  return levels;
}

FloorLevel ChooseFloorLevel(const std::vector<FloorLevel>& levels, int storey, const std::string& where) {
  MJNAV_CHECK(!levels.empty(), where << ": no horizontal surface with headroom to stand on (give --floor-z)");
  if (storey >= 0) {
    MJNAV_CHECK(storey < int(levels.size()), where << ": --storey " << storey << ": " << levels.size()
                                                   << " floor levels found (" << DescribeFloorLevels(levels) << ")");
    return levels[size_t(storey)];
  }
  return *std::max_element(levels.begin(), levels.end(), [](const FloorLevel& a, const FloorLevel& b) { return a.area < b.area; });
}

std::string DescribeFloorLevels(const std::vector<FloorLevel>& levels) {
  std::string out;
  for (const auto& l : levels) {
    char text[64];
    std::snprintf(text, sizeof text, "%s%.2f m (%.1f m^2)", out.empty() ? "" : ", ", l.z, l.area);
    out += text;
  }
  return out;
}

}  // namespace mjnav::scenes
