#pragma once
// Occlusion culling for houses: walls are solid and as high as the tallest furniture, so from
// inside a room only that room and what its doors and windows frame can be seen. Used to skip
// geoms before drawing; conservative (never drops a geom a pixel could see).

#include <array>
#include <vector>

#include <Eigen/Core>

#include "scenes/scene_spec.h"

namespace mjnav::renderer {

struct Bounds3 {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre() const { return (min + max) / 2; }
  double radius() const { return (max - min).norm() / 2; }
};

class RoomPortals {
 public:
  /// Empty (culls nothing) for scenes without rooms, e.g. imported meshes.
  RoomPortals() = default;
  explicit RoomPortals(const scenes::SceneSpec& spec);

  bool empty() const { return rooms_.empty(); }

  /// What an eye at `eye` may see, prepared once per camera position.
  class View {
   public:
    /// Whether anything inside `b` may be visible from the eye.
    bool MaySee(const Bounds3& b) const;

   private:
    friend class RoomPortals;
    struct Pyramid {
      std::array<Eigen::Vector3d, 5> normal;  // 4 sides through the eye, then the portal plane
      std::array<double, 5> offset;           // inside: normal . p >= offset
    };
    bool all_ = false;
    double wall_height_ = 0;
    std::vector<scenes::Rect> rooms_;  // rooms the eye is in
    std::vector<Pyramid> portals_;
  };
  View From(const Eigen::Vector3d& eye) const;

 private:
  struct Opening {
    Eigen::Vector2d a, b;  // ends of the opening on the wall centreline
    bool along_x = true;
    int rooms[2] = {-1, -1};
  };
  std::vector<scenes::Rect> rooms_;
  std::vector<Opening> openings_;
  double half_thickness_ = 0.05;
  double wall_height_ = 2.5;
};

}  // namespace mjnav::renderer
