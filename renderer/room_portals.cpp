#include "renderer/room_portals.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace mjnav::renderer {

namespace {

constexpr double kSlack = 0.02;  // m, added to every test so rounding never hides a geom

bool Overlaps2d(const scenes::Rect& r, const Bounds3& b) {
  return b.min.x() <= r.x1 && b.max.x() >= r.x0 && b.min.y() <= r.y1 && b.max.y() >= r.y0;
}

}  // namespace

RoomPortals::RoomPortals(const scenes::SceneSpec& spec) {
  if (spec.rooms.empty() || spec.walls.empty()) return;
  // Each room is bounded by walls on its rectangle; each wall is two half-walls, one per side.
  double thickness = 0;
  for (const auto& w : spec.walls) thickness = std::max(thickness, 2 * w.thickness);
  half_thickness_ = thickness / 2;
  wall_height_ = spec.wall_height;
  for (const auto& r : spec.rooms) rooms_.push_back(r.rect);
  auto add_opening = [&](const Eigen::Vector2d& center, bool along_x, double width, int room_a,
                         int room_b) {
    Opening o;
    Eigen::Vector2d half = along_x ? Eigen::Vector2d(width / 2, 0) : Eigen::Vector2d(0, width / 2);
    o.a = center - half;
    o.b = center + half;
    o.along_x = along_x;
    o.rooms[0] = room_a;
    o.rooms[1] = room_b;
    openings_.push_back(o);
  };
  for (const auto& d : spec.doors) add_opening(d.center, d.along_x, d.width, d.rooms[0], d.rooms[1]);
  // Windows open onto the outside, where their backdrops are.
  for (const auto& w : spec.windows) add_opening(w.center, w.along_x, w.width, w.room, -1);
}

RoomPortals::View RoomPortals::From(const Eigen::Vector3d& eye) const {
  View v;
  v.wall_height_ = wall_height_;
  if (rooms_.empty() || eye.z() >= wall_height_) {
    v.all_ = true;
    return v;
  }
  const double grow = half_thickness_ + kSlack;
  std::vector<int> in;
  for (size_t r = 0; r < rooms_.size(); ++r) {
    const scenes::Rect& x = rooms_[r];
    if (x.Contains(eye.x(), eye.y(), -grow)) in.push_back(int(r));
  }
  if (in.empty()) {  // outside every room: no walls to hide behind
    v.all_ = true;
    return v;
  }
  // Everything that reaches into the eye's rooms, shrunk a hair so the far half of a shared
  // wall (which only touches the boundary) goes to the portal test instead.
  constexpr double kHair = 1e-3;
  for (int r : in) {
    const scenes::Rect& x = rooms_[r];
    v.rooms_.push_back({x.x0 + kHair, x.y0 + kHair, x.x1 - kHair, x.y1 - kHair});
  }
  for (const Opening& o : openings_) {
    bool mine = std::count(in.begin(), in.end(), o.rooms[0]) || std::count(in.begin(), in.end(), o.rooms[1]);
    if (!mine) continue;
    bool both = std::count(in.begin(), in.end(), o.rooms[0]) && std::count(in.begin(), in.end(), o.rooms[1]);
    if (both) continue;  // the eye stands in this doorway: both rooms are already whole
    // The opening's face nearest the eye: lines of sight through the hole cross it.
    const int axis = o.along_x ? 1 : 0;  // the wall's normal axis
    const double wall = o.a[axis];
    const double side = eye[axis] >= wall ? 1.0 : -1.0;
    const double face = wall + side * half_thickness_;
    if (std::abs(eye[axis] - face) < 1e-3) {  // on the face: the pyramid degenerates
      v.all_ = true;
      return v;
    }
    Eigen::Vector3d q[4];
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d& end = (k == 0 || k == 3) ? o.a : o.b;
      Eigen::Vector3d p(end.x(), end.y(), (k < 2) ? -kSlack : wall_height_ + kSlack);
      p[axis] = face;
      // Widen the opening a little along the wall.
      const int along = 1 - axis;
      p[along] += (k == 0 || k == 3 ? -1 : 1) * kSlack;
      q[k] = p;
    }
    const Eigen::Vector3d mid = (q[0] + q[1] + q[2] + q[3]) / 4;
    View::Pyramid py;
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector3d n = (q[k] - eye).cross(q[(k + 1) % 4] - eye).normalized();
      if (n.dot(mid - eye) < 0) n = -n;
      py.normal[k] = n;
      py.offset[k] = n.dot(eye);
    }
    Eigen::Vector3d beyond = Eigen::Vector3d::Zero();
    beyond[axis] = -side;
    py.normal[4] = beyond;
    py.offset[4] = beyond.dot(mid);
    v.portals_.push_back(py);
  }
  return v;
}

bool RoomPortals::View::MaySee(const Bounds3& b) const {
  if (all_) return true;
  // Walls are solid and reach wall_height: what rises above them could show over the top.
  if (b.max.z() > wall_height_ + kSlack) return true;
  for (const auto& r : rooms_)
    if (Overlaps2d(r, b)) return true;
  const Eigen::Vector3d c = b.centre();
  const double radius = b.radius() + kSlack;
  for (const auto& p : portals_) {
    bool inside = true;
    for (int k = 0; k < 5 && inside; ++k) inside = p.normal[k].dot(c) - p.offset[k] >= -radius;
    if (inside) return true;
  }
  return false;
}

}  // namespace mjnav::renderer
