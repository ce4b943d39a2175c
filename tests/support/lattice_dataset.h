#pragma once
// Small lattice datasets for tests (no views): the default grid (0.5 m, K = 4) on an ni x nj
// lattice, every neighbour in sight, with some cells blocked.

#include <array>
#include <string>
#include <vector>

#include "core/nav_graph.h"
#include "dataset/dataset.h"

namespace mjnav::testing {

/// The states of an ni x nj lattice without the `blocked` cells (i, j).
inline dataset::Dataset LatticeDataset(int ni, int nj, const std::vector<std::array<int, 2>>& blocked = {},
                                       const std::string& scene = "lattice") {
  std::vector<uint8_t> free(size_t(ni * nj), 1);
  for (const auto& [i, j] : blocked) free[size_t(j * ni + i)] = 0;
  NavGraph g = BuildLatticeGraph(GridParams{}, {0, 0}, ni, nj, free,
                                 [](const Eigen::Vector2d&, const Eigen::Vector2d&) { return true; });
  dataset::Dataset d;
  d.scene = scene;
  dataset::FillStatesFromGraph(g, d);
  return d;
}

/// A U-shaped corridor: 9 x 7 with a wall from the bottom (i 3..5, j 0..4), so many starts have
/// a long detour (geodesic / euclidean ratio well above 1.1; up to ~20 actions).
inline dataset::Dataset UShapeDataset(const std::string& scene = "u") {
  std::vector<std::array<int, 2>> wall;
  for (int j = 0; j < 5; ++j)
    for (int i = 3; i < 6; ++i) wall.push_back({i, j});
  return LatticeDataset(9, 7, wall, scene);
}

}  // namespace mjnav::testing
