#pragma once
// Clearance by brute-force ray casting (mj_ray fans at several heights): the simple way to
// test navigability, kept as the independent check of the exact grid and as the baseline of
// bench-scenes.

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "core/nav_graph.h"

namespace mjnav::scenes {

struct RayFan {
  int directions = 32;
  int heights = 6;  ///< spread over [step_height, agent_height]
};

/// Shortest hit distance of the horizontal fans cast from `p` (infinity if nothing is hit
/// within 10 m).
double RayFanClearance(const mjModel* model, const mjData* data, const Eigen::Vector2d& p,
                       const GridParams& params, const RayFan& fan = {});

/// The lattice navigable by ray fans (clearance >= radius and floor below), for timing and
/// comparison: ni x nj points from `origin`.
std::vector<uint8_t> RayFanLattice(const mjModel* model, const mjData* data,
                                   const GridParams& params, const Eigen::Vector2d& origin,
                                   int ni, int nj, const RayFan& fan = {});

}  // namespace mjnav::scenes
