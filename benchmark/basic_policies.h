#pragma once
// The two reference agents: `random` (uniform over the allowed actions) and `oracle` (a
// path of fewest actions, the upper bound).

#include <memory>
#include <vector>

#include "benchmark/policy.h"
#include "dataset/dataset.h"

namespace mjnav::benchmark {

std::unique_ptr<Policy> MakeRandomPolicy();

/// Follows a sequence of fewest actions to the target view (among those, a metrically shortest)
/// and stops there: SPL in actions 1 (the paper's shortest path over the grid). A semantic goal
/// is its region, within `semantic_steps` actions of a view of the category (the suite's).
std::unique_ptr<Policy> MakeOraclePolicy(const std::vector<const dataset::Dataset*>& scenes, int semantic_steps = 5);

}  // namespace mjnav::benchmark
