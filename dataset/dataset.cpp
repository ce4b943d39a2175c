#include "dataset/dataset.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/path_name.h"

namespace mjnav::dataset {

void Dataset::Validate(const std::string& where) const {
  const size_t s = position.size();
  auto same = [&](size_t n, const char* field) {
    MJNAV_CHECK(n == s, where << ": " << field << " has " << n << " entries, expected " << s
                              << " (one per state)");
  };
  same(heading_deg.size(), "states/heading");
  same(node.size(), "states/node");
  same(name.size(), "states/name");
  same(next.size(), "graph/next");
  same(has_view.size(), "states/has_view");
  MJNAV_CHECK(s > 0, where << ": states/position: no states");
  // The scene name becomes a file or folder name in exports and imports.
  CheckFileName(scene, where + ": attribute 'scene'");
  MJNAV_CHECK(grid.views >= 1 && grid.views <= 360,
              where << ": views: " << grid.views << " is not in [1, 360]");
  for (double v : {grid.cell, grid.fov_deg, grid.camera_height, grid.agent_radius,
                   grid.agent_height, grid.step_height, lattice_origin.x(), lattice_origin.y()})
    MJNAV_CHECK(std::isfinite(v), where << ": a grid parameter is not finite");
  for (size_t i = 0; i < s; ++i) {
    MJNAV_CHECK(position[i].allFinite() && position[i].cwiseAbs().maxCoeff() <= 1e6,
                where << ": states/position[" << i << "]: must be finite, within 1e6 m");
    MJNAV_CHECK(std::isfinite(heading_deg[i]) && heading_deg[i] >= 0 && heading_deg[i] < 360,
                where << ": states/heading[" << i << "]: " << heading_deg[i]
                      << " is not in [0, 360) degrees");
    MJNAV_CHECK(node[i] >= 0 && node[i] < num_nodes(),
                where << ": states/node[" << i << "]: " << node[i] << " is not a node (0.."
                      << num_nodes() - 1 << ")");
    for (int a = 0; a < kNumMoves; ++a) {
      MJNAV_CHECK(next[i][a] >= -1 && next[i][a] < int(s),
                  where << ": graph/next[" << i << "][" << a << "]: " << next[i][a]
                        << " is not a state or -1");
    }
  }
  MJNAV_CHECK(node_lattice.empty() || node_lattice.size() == node_position.size(),
              where << ": nodes/lattice has " << node_lattice.size() << " entries, expected "
                    << node_position.size());
  for (size_t i = 0; i < node_position.size(); ++i)
    MJNAV_CHECK(node_position[i].allFinite(),
                where << ": nodes/position[" << i << "]: must be finite");
  for (size_t i = 0; i < visibility.size(); ++i) {
    MJNAV_CHECK(visibility[i].state >= 0 && visibility[i].state < int(s),
                where << ": visibility/state[" << i << "]: " << visibility[i].state
                      << " is not a state");
  }
  if (views.count > 0) {
    MJNAV_CHECK(views.count == int(s), where << ": views: " << views.count << " views for " << s
                                             << " states");
  }
}

std::map<int, std::string> Dataset::ObjectCategories() const {
  std::map<int, std::string> c;
  for (const auto& o : objects) c[o.id] = o.category;
  return c;
}

std::vector<int> CategoryViews(const Dataset& d, const std::string& category) {
  const std::map<int, std::string> category_of = d.ObjectCategories();
  std::vector<int> views;
  for (const auto& r : d.visibility) {
    auto it = category_of.find(r.object);
    if (r.target_candidate && it != category_of.end() && it->second == category) views.push_back(r.state);
  }
  std::sort(views.begin(), views.end());
  views.erase(std::unique(views.begin(), views.end()), views.end());
  return views;
}

void FillStatesFromGraph(const NavGraph& graph, Dataset& data) {
  const int k = graph.views();
  data.grid = graph.params();
  data.lattice_origin = graph.origin();
  data.node_position.clear();
  data.node_lattice.clear();
  for (int n = 0; n < graph.num_nodes(); ++n) {
    data.node_position.push_back(graph.NodePosition(n));
    data.node_lattice.push_back({graph.nodes()[n].i, graph.nodes()[n].j});
  }
  data.position.clear();
  data.heading_deg.clear();
  data.node.clear();
  data.name.clear();
  data.next.clear();
  for (int s = 0; s < graph.num_states(); ++s) {
    int n = graph.NodeOf(s), h = graph.HeadingOf(s);
    Eigen::Vector2d p = graph.NodePosition(n);
    data.position.emplace_back(p.x(), p.y(), graph.params().camera_height);
    data.heading_deg.push_back(graph.HeadingDeg(h));
    data.node.push_back(n);
    data.name.push_back("n" + std::to_string(n) + "_h" + std::to_string(h) + "of" +
                        std::to_string(k));
    data.next.push_back(graph.transitions()[s]);
  }
  data.has_view.assign(data.position.size(), 0);
}

NavGraph LatticeGraphOf(const Dataset& data, const std::string& where) {
  MJNAV_CHECK(!data.node_lattice.empty(),
              where << ": nodes/lattice: missing (a scan without a lattice has no NavGraph)");
  std::vector<NavGraph::Node> nodes;
  for (const auto& ij : data.node_lattice) nodes.push_back({ij[0], ij[1]});
  MJNAV_CHECK(data.num_states() == int(nodes.size()) * data.grid.views,
              where << ": states: " << data.num_states() << " states for " << nodes.size()
                    << " nodes of " << data.grid.views << " views");
  return NavGraph(data.grid, data.lattice_origin, std::move(nodes),
                  std::vector<NavGraph::Transitions>(data.next.begin(), data.next.end()));
}

}  // namespace mjnav::dataset
