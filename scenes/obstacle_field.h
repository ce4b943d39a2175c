#pragma once
// The compiled scene cut to the agent's height band: every triangle of every geom, clipped to
// z in [lo, hi] and projected on the floor plane as a small convex polygon. Distances to it
// decide navigability exactly, for generated houses and imported meshes alike.

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "scenes/scene_spec.h"

namespace mjnav::scenes {

class ObstacleField {
 public:
  struct Polygon {
    std::vector<Eigen::Vector2d> points;  ///< 1 to 5 points (degenerate ones are segments)
    int geom = -1;                        ///< geom id in the compiled model
  };

  /// `bucket` is the spatial hash pitch; `reach` the largest distance queries will ask about.
  ObstacleField(const mjModel* model, const mjData* data, double z_lo, double z_hi, double bucket,
                double reach);

  const std::vector<Polygon>& polygons() const { return polygons_; }
  /// Floor-plane bounds of all geometry (planes excluded), over all heights.
  const Rect& bounds() const { return bounds_; }

  /// True if no polygon comes closer than `radius` (<= reach) to `p`.
  bool PointClear(const Eigen::Vector2d& p, double radius) const;
  /// The geoms of the polygons closer than `radius` (<= reach) to `p`, each once.
  std::vector<int> GeomsWithin(const Eigen::Vector2d& p, double radius) const;
  /// True if a disk of `radius` moved from a to b touches no polygon.
  bool SegmentClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius) const;

 private:
  std::vector<int> Candidates(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const;

  std::vector<Polygon> polygons_;
  Rect bounds_;
  double bucket_ = 0.5;
  double reach_ = 0.5;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> buckets_;
  mutable std::vector<int> stamp_;
  mutable int stamp_now_ = 0;
};

/// Distance between segments [a, b] and [c, d] in the plane.
double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& c, const Eigen::Vector2d& d);

}  // namespace mjnav::scenes
