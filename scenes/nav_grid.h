#pragma once
// The navigation grid of a compiled scene (DESIGN.md section 3).

#include <map>

#include <mujoco/mujoco.h>

#include "core/nav_graph.h"
#include "scenes/scene_spec.h"

namespace mjnav::scenes {

/// The lattice over `bounds`: points origin + cell * (i, j), i < ni, j < nj, with the origin
/// on a multiple of the cell so lattices of one cell size line up in world coordinates.
struct LatticeFrame {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  int ni = 0;
  int nj = 0;
};
LatticeFrame LatticeOver(const Rect& bounds, double cell);

/// Lattice points of pitch `cell` over the scene's bounds are navigable when there is floor
/// under them (a downward mj_ray finds a surface within the step height of z = 0) and a
/// vertical cylinder of the agent's radius, from the step height to the agent's height,
/// touches no triangle of any geom. A move is open when the disk swept along it touches
/// nothing. Only the largest connected component is kept. Throws if nothing is navigable.
NavGraph ComputeNavGraph(const mjModel* model, const GridParams& params,
                         const std::string& scene_name);

/// What keeps the agent off floor: for every lattice point with floor under it that is not
/// navigable, each geom within the agent's radius in its height band; points blocked per geom id.
std::map<int, int> CountBlockingGeoms(const mjModel* model, const GridParams& params);

}  // namespace mjnav::scenes
