#include "benchmark/scene_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "core/error.h"

namespace mjnav::benchmark {

std::vector<int> ActionsTo(const dataset::Dataset& d, int target) { return ActionsToAny(d, {target}); }

namespace {

/// Breadth-first search from `sources` along `edges` (state -> neighbours): fewest edges to
/// each state, -1 where none reaches; `source` receives the source each was reached from.
std::vector<int> Bfs(const std::vector<std::vector<int>>& edges, const std::vector<int>& sources,
                     std::vector<int>* source) {
  std::vector<int> steps(edges.size(), -1), from(edges.size(), -1), queue;
  for (int t : sources)
    if (steps[t] < 0) {
      steps[t] = 0;
      from[t] = t;
      queue.push_back(t);
    }
  for (size_t head = 0; head < queue.size(); ++head)
    for (int p : edges[queue[head]])
      if (steps[p] < 0) {
        steps[p] = steps[queue[head]] + 1;
        from[p] = from[queue[head]];
        queue.push_back(p);
      }
  if (source) *source = std::move(from);
  return steps;
}

/// Each state's successors (forward) or predecessors (reverse) over the action graph.
std::vector<std::vector<int>> Edges(const dataset::Dataset& d, bool reverse) {
  std::vector<std::vector<int>> edges(d.num_states());
  for (int s = 0; s < d.num_states(); ++s)
    for (int t : d.next[s])
      if (t >= 0 && t != s) edges[reverse ? t : s].push_back(reverse ? s : t);
  return edges;
}

}  // namespace

std::vector<int> ActionsToAny(const dataset::Dataset& d, const std::vector<int>& targets, std::vector<int>* nearest) {
  return Bfs(Edges(d, true), targets, nearest);
}

std::vector<int> ActionsFromAny(const dataset::Dataset& d, const std::vector<int>& sources) {
  return Bfs(Edges(d, false), sources, nullptr);
}

std::vector<double> GeodesicTo(const dataset::Dataset& d, int target_node) { return GeodesicToAny(d, {target_node}); }

std::vector<std::vector<int>> NodesMovingInto(const dataset::Dataset& d) {
  std::vector<std::vector<int>> into(size_t(d.num_nodes()));
  for (int s = 0; s < d.num_states(); ++s)
    for (int a = kMoveForward; a <= kMoveRight; ++a) {
      const int t = d.next[s][a];
      if (t >= 0 && d.node[t] != d.node[s]) into[size_t(d.node[t])].push_back(d.node[s]);
    }
  for (auto& list : into) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return into;
}

std::vector<double> GeodesicToAny(const dataset::Dataset& d, const std::vector<int>& target_nodes) {
  const int nodes = d.num_nodes();
  const std::vector<std::vector<int>> into = NodesMovingInto(d);
  std::vector<double> dist(nodes, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int t : target_nodes) {
    dist[size_t(t)] = 0;
    queue.push({0.0, t});
  }
  while (!queue.empty()) {
    auto [dn, n] = queue.top();
    queue.pop();
    if (dn > dist[n]) continue;
    for (int p : into[n]) {
      double len = (d.node_position[p] - d.node_position[n]).norm();
      if (dn + len < dist[p] - 1e-12) {
        dist[p] = dn + len;
        queue.push({dist[p], p});
      }
    }
  }
  return dist;
}

HeadingTest ParseHeadingTest(const std::string& name, const std::string& flag) {
  if (name == "strict") return HeadingTest::kStrict;
  MJNAV_CHECK(name == "inclusive", flag << ": " << name << ": expected strict (the authors' < angle) or inclusive (<= angle)");
  return HeadingTest::kInclusive;
}

bool InGoalRegion(const dataset::Dataset& d, int state, int target, double distance, double angle_deg, HeadingTest test) {
  Eigen::Vector2d a = d.position[state].head<2>(), b = d.position[target].head<2>();
  double diff = std::fmod(std::abs(d.heading_deg[state] - d.heading_deg[target]), 360.0);
  if (diff > 180.0) diff = 360.0 - diff;
  // A tolerance of 1e-9 either way for headings summed in another order; the target's own
  // heading is inside under either test, a tolerance of 0 included.
  const bool heading = diff <= 1e-9 || (test == HeadingTest::kStrict ? diff < angle_deg - 1e-9 : diff <= angle_deg + 1e-9);
  return (a - b).norm() <= distance + 1e-9 && heading;
}

}  // namespace mjnav::benchmark
