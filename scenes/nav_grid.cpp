#include "scenes/nav_grid.h"

#include <cmath>

#include "core/error.h"
#include "core/limits.h"
#include "scenes/mujoco_model.h"
#include "scenes/obstacle_field.h"

namespace mjnav::scenes {

namespace {

/// A downward ray from the step height finds a surface within reach of z = 0.
bool FloorUnder(const mjModel* model, mjData* data, const Eigen::Vector2d& p, const GridParams& params) {
  const mjtNum down[3] = {0, 0, -1};
  const mjtNum start[3] = {p.x(), p.y(), params.step_height};
  int geom = -1;
  mjtNum dist = mj_ray(model, data, start, down, nullptr, 1, -1, &geom);
  return dist >= 0 && dist <= params.step_height + 0.15;
}

ObstacleField BuildField(const mjModel* model, const mjData* data, const GridParams& params,
                         const std::string& scene_name) {
  try {
    return ObstacleField(model, data, params.step_height, params.agent_height, params.cell, params.agent_radius);
  } catch (const Error& e) {
    MJNAV_FAIL(scene_name << ": " << e.what());
  }
}

}  // namespace

LatticeFrame LatticeOver(const Rect& b, double cell) {
  LatticeFrame f;
  f.origin = Eigen::Vector2d(cell * std::floor(b.x0 / cell), cell * std::floor(b.y0 / cell));
  f.ni = static_cast<int>(std::ceil((b.x1 - f.origin.x()) / cell)) + 1;
  f.nj = static_cast<int>(std::ceil((b.y1 - f.origin.y()) / cell)) + 1;
  return f;
}

NavGraph ComputeNavGraph(const mjModel* model, const GridParams& params,
                         const std::string& scene_name) {
  params.Validate();
  DataPtr data = MakeData(model);
  const ObstacleField field = BuildField(model, data.get(), params, scene_name);
  const double cell = params.cell;
  const LatticeFrame frame = LatticeOver(field.bounds(), cell);
  const Eigen::Vector2d origin = frame.origin;
  const int ni = frame.ni, nj = frame.nj;
  MJNAV_CHECK(static_cast<long long>(ni) * nj <= kMaxLatticePoints,
              scene_name << ": scene is too large for a grid of " << cell << " m (" << ni << " x "
                         << nj << " lattice points, the limit is " << kMaxLatticePoints << ")");

  std::vector<uint8_t> free(static_cast<size_t>(ni) * nj, 0);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      Eigen::Vector2d p = origin + cell * Eigen::Vector2d(i, j);
      if (field.PointClear(p, params.agent_radius) && FloorUnder(model, data.get(), p, params))
        free[static_cast<size_t>(j) * ni + i] = 1;
    }
  NavGraph graph = BuildLatticeGraph(
      params, origin, ni, nj, free,
      [&](const Eigen::Vector2d& a, const Eigen::Vector2d& c) {
        return field.SegmentClear(a, c, params.agent_radius);
      });
  MJNAV_CHECK(graph.num_nodes() > 0,
              scene_name << ": no navigable node (no floor point has " << params.agent_radius
                         << " m of clearance; try a smaller --agent-radius or --cell)");
  return graph;
}

std::map<int, int> CountBlockingGeoms(const mjModel* model, const GridParams& params) {
  DataPtr data = MakeData(model);
  const ObstacleField field = BuildField(model, data.get(), params, "scene");
  const LatticeFrame frame = LatticeOver(field.bounds(), params.cell);
  std::map<int, int> count;
  if (static_cast<long long>(frame.ni) * frame.nj > kMaxLatticePoints) return count;
  for (int j = 0; j < frame.nj; ++j)
    for (int i = 0; i < frame.ni; ++i) {
      Eigen::Vector2d p = frame.origin + params.cell * Eigen::Vector2d(i, j);
      if (!FloorUnder(model, data.get(), p, params)) continue;
      for (int g : field.GeomsWithin(p, params.agent_radius)) ++count[g];
    }
  return count;
}

}  // namespace mjnav::scenes
