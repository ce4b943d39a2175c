#include "benchmark/scene_graph.h"

#include <cmath>
#include <limits>
#include <queue>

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

std::vector<double> GeodesicTo(const dataset::Dataset& d, int target_node) {
  const int nodes = d.num_nodes();
  // Reverse translation edges between nodes.
  std::vector<std::vector<int>> into(nodes);
  for (int s = 0; s < d.num_states(); ++s)
    for (int a = kMoveForward; a <= kMoveRight; ++a) {
      int t = d.next[s][a];
      if (t >= 0 && d.node[t] != d.node[s]) into[d.node[t]].push_back(d.node[s]);
    }
  std::vector<double> dist(nodes, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[target_node] = 0;
  queue.push({0.0, target_node});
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

bool InGoalRegion(const dataset::Dataset& d, int state, int target, double distance, double angle_deg) {
  Eigen::Vector2d a = d.position[state].head<2>(), b = d.position[target].head<2>();
  double diff = std::fmod(std::abs(d.heading_deg[state] - d.heading_deg[target]), 360.0);
  if (diff > 180.0) diff = 360.0 - diff;
  return (a - b).norm() <= distance + 1e-9 && diff <= angle_deg + 1e-9;
}

}  // namespace mjnav::benchmark
