#pragma once
// Distances on a dataset's graph (no rendering): fewest actions to a target state, and the
// geodesic in metres to a target node along translation moves. Works for lattices and scans.

#include <string>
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

/// Per node, the nodes one translation away that move into it (sorted, each once): the
/// reverse moves between locations that the geodesics search.
std::vector<std::vector<int>> NodesMovingInto(const dataset::Dataset& data);

/// Geodesic metres from every node to `target_node` along translations (edge length = distance
/// between the node positions), infinity where unreachable.
std::vector<double> GeodesicTo(const dataset::Dataset& data, int target_node);

/// The same to the nearest of `target_nodes`.
std::vector<double> GeodesicToAny(const dataset::Dataset& data, const std::vector<int>& target_nodes);

/// The goal region's heading test (docs/PROTOCOL.md). kStrict, the NeoNav authors' evaluation:
/// the heading differs from the target's by less than the tolerance; with 90 degrees that is
/// the target's heading alone for K = 4, 0 and +-60 for K = 6, 0, +-30 and +-60 for K = 12.
/// kInclusive also admits a difference of exactly the tolerance (for K = 4 the two headings at
/// right angles to the target's, which share nothing of its view).
enum class HeadingTest { kStrict, kInclusive };

/// The test named "strict" or "inclusive" (an error names the flag and the choices).
HeadingTest ParseHeadingTest(const std::string& name, const std::string& flag);

/// Inside the goal region of `target`: within `distance` m of its position (floor plane) and
/// within `angle_deg` of its heading under `test` (its own heading is always inside).
bool InGoalRegion(const dataset::Dataset& data, int state, int target, double distance, double angle_deg,
                  HeadingTest test = HeadingTest::kStrict);

/// The goal region of a target view, as the bench scores it (and the trainers label it): within
/// `radius_m` of the target's position and `angle_deg` of its heading under `heading`.
struct GoalRegion {
  double radius_m = 1.0;
  double angle_deg = 90.0;
  HeadingTest heading = HeadingTest::kStrict;  ///< `< angle_deg`, as the authors' code
  bool Contains(const dataset::Dataset& data, int state, int target) const {
    return InGoalRegion(data, state, target, radius_m, angle_deg, heading);
  }
};

}  // namespace mjnav::benchmark
