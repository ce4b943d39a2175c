#pragma once
// Top-down trajectory maps as SVG: the navigable nodes, walls and obstacles (the blocked moves
// of a rendered lattice), objects as footprints, the start and target views with their
// headings, the goal region, and each agent's path in its own colour.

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

std::string TrajectoryMapSvg(const dataset::Dataset& data, const benchmark::Task& task,
                             const std::vector<AgentPath>& paths, const MapLabels& labels);

}  // namespace mjnav::results
