#pragma once
// The K views a model sees at a state: its node's views counter-clockwise from its heading.
// The agents, the Python environment and the bench's observations all take them from here.

#include <string>
#include <vector>

#include "dataset/dataset.h"

namespace mjnav::dataset {

/// Fails naming `where` unless a model of `k` views can take the data's views per node: k must
/// divide them (12 views per AVD location feed K = 1, 2, 3, 4, 6 or 12).
void CheckModelViews(const Dataset& data, int k, const std::string& where);

/// The `k` views a model takes at `state`'s node: counter-clockwise from `state` (view 0 = its
/// heading), every (views per node / k)-th rotate_ccw step, so 360/k degrees apart (AVD's 12
/// views, 30 degrees apart, give the paper's 6 views 60 degrees apart for k = 6).
std::vector<int> NodeViews(const Dataset& data, int state, int k);

}  // namespace mjnav::dataset
