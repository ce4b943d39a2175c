#include "scenes/ray_probe.h"

#include <cmath>
#include <limits>

namespace mjnav::scenes {

double RayFanClearance(const mjModel* model, const mjData* data, const Eigen::Vector2d& p,
                       const GridParams& params, const RayFan& fan) {
  double best = std::numeric_limits<double>::infinity();
  for (int h = 0; h < fan.heights; ++h) {
    double z = params.step_height +
               (params.agent_height - params.step_height) * (h + 0.5) / fan.heights;
    for (int k = 0; k < fan.directions; ++k) {
      double a = 2 * M_PI * k / fan.directions;
      const mjtNum start[3] = {p.x(), p.y(), z};
      const mjtNum dir[3] = {std::cos(a), std::sin(a), 0};
      int geom = -1;
      mjtNum d = mj_ray(model, data, start, dir, nullptr, 1, -1, &geom);
      if (d >= 0 && d < 10) best = std::min(best, static_cast<double>(d));
    }
  }
  return best;
}

std::vector<uint8_t> RayFanLattice(const mjModel* model, const mjData* data,
                                   const GridParams& params, const Eigen::Vector2d& origin,
                                   int ni, int nj, const RayFan& fan) {
  std::vector<uint8_t> free(static_cast<size_t>(ni) * nj, 0);
  const mjtNum down[3] = {0, 0, -1};
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      Eigen::Vector2d p = origin + params.cell * Eigen::Vector2d(i, j);
      const mjtNum start[3] = {p.x(), p.y(), params.step_height};
      int geom = -1;
      mjtNum floor = mj_ray(model, data, start, down, nullptr, 1, -1, &geom);
      if (floor < 0 || floor > params.step_height + 0.15) continue;
      free[static_cast<size_t>(j) * ni + i] =
          RayFanClearance(model, data, p, params, fan) >= params.agent_radius;
    }
  return free;
}

}  // namespace mjnav::scenes
