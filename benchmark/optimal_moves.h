#pragma once
// The moves that bring an agent one action closer to a goal: the expert's labels for the
// trainers and the optimal actions the Python environment reports.

#include <array>
#include <cstdint>
#include <vector>

#include "core/nav_graph.h"
#include "dataset/dataset.h"

namespace mjnav::benchmark {

/// The moves one action closer by `steps` (fewest actions to a goal per state) at `state`, as
/// bits; `next_view`, when given, receives their next states (the others untouched).
uint8_t MovesCloser(const dataset::Dataset& data, const std::vector<int>& steps, int state,
                    std::array<int, kNumActions>* next_view = nullptr);

}  // namespace mjnav::benchmark
