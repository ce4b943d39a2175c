#pragma once
// Top-down trajectory maps as SVG: the navigable nodes, the scene's real walls (or, for scans
// and when the scene folder is not at hand, the blocked moves of the lattice), objects as
// footprints with labels that do not overlap, the start and target views with their headings,
// the goal region, and each agent's path in its own colour, paths side by side where they
// share edges.

#include <string>
#include <vector>

#include "benchmark/episodes.h"
#include "dataset/dataset.h"

namespace mjnav::results {

struct AgentPath {
  std::string agent;
  std::vector<int> states;  ///< start, then the state after every action
  bool success = false;
};

struct MapLabels {
  std::string title;
  std::string goal;          ///< e.g. the target category or "views of TV"
  double goal_radius = 1.0;  ///< m, drawn around the target view (0: none)
};

/// Wall outlines of a scene in the floor plane, metres (from its scene.json).
using WallPolygons = std::vector<std::vector<Eigen::Vector2d>>;

/// `walls` (may be null or empty): drawn instead of the lattice's blocked moves.
std::string TrajectoryMapSvg(const dataset::Dataset& data, const benchmark::Task& task,
                             const std::vector<AgentPath>& paths, const MapLabels& labels,
                             const WallPolygons* walls = nullptr);

}  // namespace mjnav::results
