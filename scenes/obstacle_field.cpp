#include "scenes/obstacle_field.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/limits.h"

namespace mjnav::scenes {
namespace {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  Vec2 ab = b - a;
  double len2 = ab.squaredNorm();
  double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

bool SegmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

bool InsidePolygon(const Vec2& p, const std::vector<Vec2>& poly) {
  if (poly.size() < 3) return false;
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double PolygonPointDistance(const std::vector<Vec2>& poly, const Vec2& p) {
  if (InsidePolygon(p, poly)) return 0.0;
  double best = (poly[0] - p).norm();
  size_t edges = poly.size() == 1 ? 0 : poly.size() == 2 ? 1 : poly.size();
  for (size_t i = 0; i < edges; ++i)
    best = std::min(best, PointSegmentDistance(p, poly[i], poly[(i + 1) % poly.size()]));
  return best;
}

double PolygonSegmentDistance(const std::vector<Vec2>& poly, const Vec2& a, const Vec2& b) {
  if (InsidePolygon(a, poly) || InsidePolygon(b, poly)) return 0.0;
  if (poly.size() == 1) return PointSegmentDistance(poly[0], a, b);
  double best = 1e30;
  size_t edges = poly.size() == 2 ? 1 : poly.size();
  for (size_t i = 0; i < edges; ++i)
    best = std::min(best, SegmentDistance(a, b, poly[i], poly[(i + 1) % poly.size()]));
  return best;
}

// Clips a polygon to z >= lo (sign = +1) or z <= hi (sign = -1).
std::vector<Vec3> ClipZ(const std::vector<Vec3>& in, double level, double sign) {
  std::vector<Vec3> out;
  for (size_t i = 0; i < in.size(); ++i) {
    const Vec3& p = in[i];
    const Vec3& q = in[(i + 1) % in.size()];
    double dp = sign * (p.z() - level), dq = sign * (q.z() - level);
    if (dp >= 0) out.push_back(p);
    if ((dp >= 0) != (dq >= 0)) out.push_back(p + (q - p) * (dp / (dp - dq)));
  }
  return out;
}

void BoxTriangles(const Vec3& half, std::vector<std::array<Vec3, 3>>& tris) {
  Vec3 c[8];
  for (int k = 0; k < 8; ++k)
    c[k] = Vec3(k & 1 ? half.x() : -half.x(), k & 2 ? half.y() : -half.y(), k & 4 ? half.z() : -half.z());
  static constexpr int kFaces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                        {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                        {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : kFaces) tris.push_back({c[f[0]], c[f[1]], c[f[2]]});
}

}  // namespace

double SegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (SegmentsIntersect(a, b, c, d)) return 0.0;
  return std::min({PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d),
                   PointSegmentDistance(c, a, b), PointSegmentDistance(d, a, b)});
}

ObstacleField::ObstacleField(const mjModel* m, const mjData* d, double z_lo, double z_hi,
                             double bucket, double reach)
    : bucket_(bucket), reach_(reach) {
  bool any = false;
  std::vector<std::array<Vec3, 3>> local;
  for (int g = 0; g < m->ngeom; ++g) {
    local.clear();
    const int type = m->geom_type[g];
    if (type == mjGEOM_PLANE || type == mjGEOM_HFIELD) continue;
    if (type == mjGEOM_MESH) {
      int mesh = m->geom_dataid[g];
      const float* vert = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
      const int* face = m->mesh_face + 3 * m->mesh_faceadr[mesh];
      for (int f = 0; f < m->mesh_facenum[mesh]; ++f) {
        std::array<Vec3, 3> t;
        for (int k = 0; k < 3; ++k) {
          const float* v = vert + 3 * face[3 * f + k];
          t[k] = Vec3(v[0], v[1], v[2]);
        }
        local.push_back(t);
      }
    } else {
      // Boxes exactly; other primitives by their bounding box (conservative).
      const mjtNum* s = m->geom_size + 3 * g;
      Vec3 half = type == mjGEOM_BOX       ? Vec3(s[0], s[1], s[2])
                  : type == mjGEOM_SPHERE  ? Vec3(s[0], s[0], s[0])
                  : type == mjGEOM_CAPSULE ? Vec3(s[0], s[0], s[1] + s[0])
                  : type == mjGEOM_CYLINDER ? Vec3(s[0], s[0], s[1])
                                            : Vec3(s[0], s[1], s[2]);
      BoxTriangles(half, local);
    }
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rot(d->geom_xmat + 9 * g);
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 1>> pos(d->geom_xpos + 3 * g);
    for (const auto& t : local) {
      std::vector<Vec3> poly;
      for (const Vec3& v : t) {
        Vec3 w = rot * v + pos;
        poly.push_back(w);
        if (!any) bounds_ = {w.x(), w.y(), w.x(), w.y()};
        any = true;
        bounds_.x0 = std::min(bounds_.x0, w.x());
        bounds_.y0 = std::min(bounds_.y0, w.y());
        bounds_.x1 = std::max(bounds_.x1, w.x());
        bounds_.y1 = std::max(bounds_.y1, w.y());
      }
      poly = ClipZ(ClipZ(poly, z_lo, 1.0), z_hi, -1.0);
      if (poly.empty()) continue;
      Polygon p;
      p.geom = g;
      for (const Vec3& v : poly) {
        Vec2 q(v.x(), v.y());
        if (p.points.empty() || (q - p.points.back()).norm() > 1e-9) p.points.push_back(q);
      }
      polygons_.push_back(std::move(p));
    }
  }
  MJNAV_CHECK(any, "scene has no geometry to navigate in");
  // Checked before the lattice and the buckets are sized from the extent.
  MJNAV_CHECK(std::isfinite(bounds_.width()) && std::isfinite(bounds_.depth()) &&
                  bounds_.width() <= kMaxSceneExtent && bounds_.depth() <= kMaxSceneExtent,
              "scene geometry spans " << bounds_.width() << " x " << bounds_.depth()
                                      << " m; at most " << kMaxSceneExtent << " m a side are gridded");
  const double cells = (bounds_.width() / bucket_ + 3) * (bounds_.depth() / bucket_ + 3);
  MJNAV_CHECK(cells <= double(kMaxLatticePoints),
              "scene geometry spans " << bounds_.width() << " x " << bounds_.depth() << " m: more than "
                                      << kMaxLatticePoints << " lattice points at a " << bucket_
                                      << " m cell");
  // Spatial hash: each polygon goes into every bucket its bounds, grown by reach, overlap.
  origin_ = Vec2(bounds_.x0 - reach_ - bucket_, bounds_.y0 - reach_ - bucket_);
  nx_ = static_cast<int>(std::ceil((bounds_.width() + 2 * (reach_ + bucket_)) / bucket_)) + 1;
  ny_ = static_cast<int>(std::ceil((bounds_.depth() + 2 * (reach_ + bucket_)) / bucket_)) + 1;
  buckets_.assign(static_cast<size_t>(nx_) * ny_, {});
  for (int k = 0; k < static_cast<int>(polygons_.size()); ++k) {
    Vec2 lo = polygons_[k].points[0], hi = lo;
    for (const Vec2& p : polygons_[k].points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    int i0 = std::max(0, static_cast<int>((lo.x() - reach_ - origin_.x()) / bucket_));
    int j0 = std::max(0, static_cast<int>((lo.y() - reach_ - origin_.y()) / bucket_));
    int i1 = std::min(nx_ - 1, static_cast<int>((hi.x() + reach_ - origin_.x()) / bucket_));
    int j1 = std::min(ny_ - 1, static_cast<int>((hi.y() + reach_ - origin_.y()) / bucket_));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) buckets_[static_cast<size_t>(j) * nx_ + i].push_back(k);
  }
  stamp_.assign(polygons_.size(), 0);
}

std::vector<int> ObstacleField::Candidates(const Vec2& lo, const Vec2& hi) const {
  std::vector<int> out;
  ++stamp_now_;
  int i0 = std::max(0, static_cast<int>((lo.x() - origin_.x()) / bucket_));
  int j0 = std::max(0, static_cast<int>((lo.y() - origin_.y()) / bucket_));
  int i1 = std::min(nx_ - 1, static_cast<int>((hi.x() - origin_.x()) / bucket_));
  int j1 = std::min(ny_ - 1, static_cast<int>((hi.y() - origin_.y()) / bucket_));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      for (int k : buckets_[static_cast<size_t>(j) * nx_ + i])
        if (stamp_[k] != stamp_now_) {
          stamp_[k] = stamp_now_;
          out.push_back(k);
        }
  return out;
}

bool ObstacleField::PointClear(const Vec2& p, double radius) const {
  MJNAV_CHECK(radius <= reach_ + 1e-12, "clearance query beyond the field's reach");
  for (int k : Candidates(p, p))
    if (PolygonPointDistance(polygons_[k].points, p) < radius) return false;
  return true;
}

std::vector<int> ObstacleField::GeomsWithin(const Vec2& p, double radius) const {
  MJNAV_CHECK(radius <= reach_ + 1e-12, "clearance query beyond the field's reach");
  std::vector<int> geoms;
  for (int k : Candidates(p, p))
    if (PolygonPointDistance(polygons_[k].points, p) < radius &&
        std::find(geoms.begin(), geoms.end(), polygons_[k].geom) == geoms.end())
      geoms.push_back(polygons_[k].geom);
  return geoms;
}

bool ObstacleField::SegmentClear(const Vec2& a, const Vec2& b, double radius) const {
  MJNAV_CHECK(radius <= reach_ + 1e-12, "clearance query beyond the field's reach");
  for (int k : Candidates(a.cwiseMin(b), a.cwiseMax(b)))
    if (PolygonSegmentDistance(polygons_[k].points, a, b) < radius) return false;
  return true;
}

}  // namespace mjnav::scenes
