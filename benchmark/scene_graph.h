#pragma once
// Distances on a dataset's graph (no rendering): fewest actions to a target state, and the
// geodesic in metres to a target node along translation moves. Works for lattices and scans.

#include <vector>

#include "dataset/dataset.h"

namespace mjnav::benchmark {

/// Fewest actions from every state to `target`, -1 where it cannot be reached.
std::vector<int> ActionsTo(const dataset::Dataset& data, int target);

/// Fewest actions from every state to the nearest of `targets`, -1 where none can be reached;
/// `nearest`, when given, receives which target that is (the first of `targets` on ties).
std::vector<int> ActionsToAny(const dataset::Dataset& data, const std::vector<int>& targets,
                              std::vector<int>* nearest = nullptr);

/// Fewest actions from the nearest of `sources` to every state, -1 where none reaches it.
std::vector<int> ActionsFromAny(const dataset::Dataset& data, const std::vector<int>& sources);

/// Geodesic metres from every node to `target_node` along translations (edge length = distance
/// between the node positions), infinity where unreachable.
std::vector<double> GeodesicTo(const dataset::Dataset& data, int target_node);

/// Inside the goal region of `target`: within `distance` m of its position (floor plane) and
/// `angle_deg` of its heading.
bool InGoalRegion(const dataset::Dataset& data, int state, int target, double distance, double angle_deg);

}  // namespace mjnav::benchmark
