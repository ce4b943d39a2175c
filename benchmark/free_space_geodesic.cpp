#include "benchmark/free_space_geodesic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <set>

#include "benchmark/scene_graph.h"

namespace mjnav::benchmark {

namespace {

/// A lattice's nodes by (i, j) and its moves between nodes, for line-of-sight tests.
class FreeRegion {
 public:
  /// `into`: NodesMovingInto(d).
  FreeRegion(const dataset::Dataset& d, const std::vector<std::vector<int>>& into) : d_(d) {
    for (int n = 0; n < d.num_nodes(); ++n) node_at_[{d.node_lattice[n][0], d.node_lattice[n][1]}] = n;
    for (int n = 0; n < d.num_nodes(); ++n)
      for (int p : into[size_t(n)]) moves_.insert(std::minmax(p, n));
  }

  /// Whether the straight segment between two nodes stays in the free region.
  bool Sees(int from, int to) const {
    const Eigen::Vector2d a = Lattice(from), b = Lattice(to);
    // The parameters where the segment crosses a lattice line: between two of them it lies in
    // one square (or on one line).
    std::vector<double> cuts = {0.0, 1.0};
    for (int axis = 0; axis < 2; ++axis) {
      if (a[axis] == b[axis]) continue;
      const double lo = std::min(a[axis], b[axis]), hi = std::max(a[axis], b[axis]);
      for (double x = std::ceil(lo); x <= hi; x += 1) cuts.push_back((x - a[axis]) / (b[axis] - a[axis]));
    }
    std::sort(cuts.begin(), cuts.end());
    for (size_t k = 0; k + 1 < cuts.size(); ++k) {
      if (cuts[k + 1] - cuts[k] < 1e-12) continue;
      if (!FreeAt(a + 0.5 * (cuts[k] + cuts[k + 1]) * (b - a))) return false;
    }
    return true;
  }

 private:
  Eigen::Vector2d Lattice(int n) const { return {double(d_.node_lattice[n][0]), double(d_.node_lattice[n][1])}; }
  int NodeAt(int i, int j) const {
    auto it = node_at_.find({i, j});
    return it == node_at_.end() ? -1 : it->second;
  }
  bool Move(int i0, int j0, int i1, int j1) const {
    const int a = NodeAt(i0, j0), b = NodeAt(i1, j1);
    return a >= 0 && b >= 0 && moves_.count(std::minmax(a, b)) > 0;
  }
  /// Square (i, j) to (i + 1, j + 1): its four corners are nodes joined by its four sides.
  bool SquareFree(int i, int j) const {
    return Move(i, j, i + 1, j) && Move(i, j, i, j + 1) && Move(i + 1, j, i + 1, j + 1) && Move(i, j + 1, i + 1, j + 1);
  }
  /// A point of a segment between two lattice crossings (lattice coordinates).
  bool FreeAt(const Eigen::Vector2d& p) const {
    const double eps = 1e-9;
    const bool on_column = std::fabs(p.x() - std::round(p.x())) < eps, on_row = std::fabs(p.y() - std::round(p.y())) < eps;
    const int i = int(std::floor(p.x() + (on_column ? 0.5 : 0.0))), j = int(std::floor(p.y() + (on_row ? 0.5 : 0.0)));
    if (on_column && on_row) return NodeAt(i, j) >= 0;
    if (on_column) {  // on the line x = i, between rows floor(y) and floor(y) + 1
      const int r = int(std::floor(p.y()));
      return Move(i, r, i, r + 1) || SquareFree(i - 1, r) || SquareFree(i, r);
    }
    if (on_row) {
      const int c = int(std::floor(p.x()));
      return Move(c, j, c + 1, j) || SquareFree(c, j - 1) || SquareFree(c, j);
    }
    if (SquareFree(i, j)) return true;
    // Inside a square that is not free: only along one of its diagonal moves (K = 8).
    const double u = p.x() - i, v = p.y() - j;
    return (std::fabs(u - v) < eps && Move(i, j, i + 1, j + 1)) || (std::fabs(u + v - 1) < eps && Move(i + 1, j, i, j + 1));
  }

  const dataset::Dataset& d_;
  std::map<std::pair<int, int>, int> node_at_;
  std::set<std::pair<int, int>> moves_;
};

}  // namespace

std::vector<double> FreeSpaceGeodesicTo(const dataset::Dataset& d, const std::vector<int>& target_nodes) {
  if (d.node_lattice.empty()) return GeodesicToAny(d, target_nodes);
  const int nodes = d.num_nodes();
  const std::vector<std::vector<int>> into = NodesMovingInto(d);
  const FreeRegion region(d, into);
  auto length = [&](int a, int b) { return (d.node_position[a] - d.node_position[b]).norm(); };
  std::vector<double> dist(nodes, std::numeric_limits<double>::infinity());
  std::vector<int> parent(nodes, -1);
  std::vector<char> done(nodes, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int t : target_nodes) {
    dist[t] = 0;
    parent[t] = t;
    queue.push({0.0, t});
  }
  while (!queue.empty()) {
    const int n = queue.top().second;
    queue.pop();
    if (done[n]) continue;
    done[n] = 1;
    for (int p : into[n]) {
      if (done[p]) continue;
      // Theta*: straight to n's parent when p sees it, else through n.
      const int via = region.Sees(p, parent[n]) ? parent[n] : n;
      const double c = dist[via] + length(p, via);
      if (c < dist[p] - 1e-12) {
        dist[p] = c;
        parent[p] = via;
        queue.push({c, p});
      }
    }
  }
  return dist;
}

}  // namespace mjnav::benchmark
