#include "dataset/node_views.h"

#include "core/error.h"

namespace mjnav::dataset {

void CheckModelViews(const Dataset& data, int k, const std::string& where) {
  MJNAV_CHECK(k >= 1 && data.grid.views % k == 0,
              where << ": " << data.grid.views << " views per node cannot feed a model of " << k
                    << " views (K must divide " << data.grid.views << "; train with --views)");
}

std::vector<int> NodeViews(const Dataset& data, int state, int k) {
  CheckModelViews(data, k, data.scene);
  const int stride = data.grid.views / k;
  std::vector<int> views = {state};
  int s = state;
  for (int i = 1; i < data.grid.views; ++i) {
    s = data.next[s][kRotateCcw];
    MJNAV_CHECK(s >= 0 && data.node[s] == data.node[state],
                data.scene << ": state " << state << ": rotate_ccw does not stay at its node");
    if (i % stride == 0) views.push_back(s);
  }
  return views;
}

}  // namespace mjnav::dataset
