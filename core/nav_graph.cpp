#include "core/nav_graph.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "core/error.h"
#include "core/limits.h"

namespace mjnav {
namespace {

constexpr const char* kActionNames[kNumActions] = {
    "move_forward", "move_back", "move_left", "move_right", "rotate_ccw", "rotate_cw", "stop"};

// Direction offsets of translations relative to the heading, degrees.
constexpr double kTranslationAngle[4] = {0.0, 180.0, 90.0, -90.0};

bool IsTranslation(int action) { return action >= kMoveForward && action <= kMoveRight; }

}  // namespace

const char* ActionName(int action) {
  MJNAV_CHECK(action >= 0 && action < kNumActions, "action " << action << " is out of range");
  return kActionNames[action];
}

void GridParams::Validate() const {
  MJNAV_CHECK(cell >= 0.25 && cell <= 0.5, "cell: " << cell << " is outside [0.25, 0.5] m");
  MJNAV_CHECK(views == 4 || views == 6 || views == 8 || views == 12,
              "views: " << views << " is not one of 4, 6, 8, 12");
  MJNAV_CHECK(agent_radius > 0 && agent_radius <= 1.0,
              "agent_radius: " << agent_radius << " is outside (0, 1] m");
  MJNAV_CHECK(camera_height > 0 && camera_height <= 3.0,
              "camera_height: " << camera_height << " is outside (0, 3] m");
  MJNAV_CHECK(agent_height >= camera_height && agent_height <= 3.0,
              "agent_height: " << agent_height << " must be in [camera_height, 3] m");
  MJNAV_CHECK(step_height >= 0 && step_height < agent_height,
              "step_height: " << step_height << " must be in [0, agent_height) m");
  MJNAV_CHECK(fov_deg >= 10 && fov_deg <= 170, "fov_deg: " << fov_deg << " is outside [10, 170]");
}

Json GridParams::ToJson() const {
  return Json{{"cell", cell},
              {"views", views},
              {"agent_radius", agent_radius},
              {"agent_height", agent_height},
              {"step_height", step_height},
              {"camera_height", camera_height},
              {"fov_deg", fov_deg}};
}

GridParams GridParams::FromJson(const JsonField& field) {
  field.AllowOnly({"cell", "views", "agent_radius", "agent_height", "step_height",
                   "camera_height", "fov_deg"});
  GridParams p;
  p.cell = field["cell"].Number();
  p.views = field["views"].Int();
  p.agent_radius = field["agent_radius"].Number();
  p.agent_height = field["agent_height"].Number();
  p.step_height = field["step_height"].Number();
  p.camera_height = field["camera_height"].Number();
  p.fov_deg = field["fov_deg"].Number();
  try {
    p.Validate();
  } catch (const Error& e) {
    field.Fail(e.what());
  }
  return p;
}

std::array<int, 2> TranslationOffset(int views, int heading, int action) {
  MJNAV_CHECK(IsTranslation(action), "action " << action << " is not a translation");
  double deg = 360.0 * heading / views + kTranslationAngle[action];
  int octant = static_cast<int>(std::lround(deg / 45.0));
  octant = ((octant % 8) + 8) % 8;
  static constexpr int kDi[8] = {1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr int kDj[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  return {kDi[octant], kDj[octant]};
}

NavGraph::NavGraph(GridParams params, Eigen::Vector2d origin, std::vector<Node> nodes,
                   std::vector<Transitions> next)
    : params_(params), origin_(origin), nodes_(std::move(nodes)), next_(std::move(next)) {
  MJNAV_CHECK(static_cast<int>(next_.size()) == num_states(),
              "navigation graph: " << next_.size() << " transition rows for " << num_states()
                                   << " states");
  if (nodes_.empty()) return;
  int max_i = nodes_[0].i, max_j = nodes_[0].j;
  min_i_ = nodes_[0].i;
  min_j_ = nodes_[0].j;
  for (const Node& n : nodes_) {
    min_i_ = std::min(min_i_, n.i);
    min_j_ = std::min(min_j_, n.j);
    max_i = std::max(max_i, n.i);
    max_j = std::max(max_j, n.j);
  }
  // In 64 bits: indices from a file may span INT_MIN..INT_MAX.
  const int64_t span_i = int64_t(max_i) - min_i_ + 1, span_j = int64_t(max_j) - min_j_ + 1;
  MJNAV_CHECK(span_i <= kMaxLatticePoints && span_j <= kMaxLatticePoints &&
                  span_i * span_j <= kMaxLatticePoints,
              "navigation graph: the nodes span " << span_i << " x " << span_j
                                                  << " lattice points, more than the limit of "
                                                  << kMaxLatticePoints);
  span_i_ = int(span_i);
  span_j_ = int(span_j);
  node_index_.assign(static_cast<size_t>(span_i_) * span_j_, -1);
  for (int k = 0; k < num_nodes(); ++k) {
    int& slot = node_index_[(nodes_[k].j - min_j_) * span_i_ + (nodes_[k].i - min_i_)];
    MJNAV_CHECK(slot < 0, "navigation graph: node " << k << " repeats lattice point ("
                                                    << nodes_[k].i << ", " << nodes_[k].j << ")");
    slot = k;
  }
}

Eigen::Vector2d NavGraph::NodePosition(int node) const {
  const Node& n = nodes_[node];
  return origin_ + params_.cell * Eigen::Vector2d(n.i, n.j);
}

int NavGraph::FindNode(int i, int j) const {
  int64_t di = int64_t(i) - min_i_, dj = int64_t(j) - min_j_;
  if (di < 0 || dj < 0 || di >= span_i_ || dj >= span_j_) return -1;
  return node_index_[size_t(dj) * span_i_ + size_t(di)];
}

int NavGraph::Next(int state, int action) const {
  MJNAV_CHECK(state >= 0 && state < num_states(), "state " << state << " is out of range");
  MJNAV_CHECK(action >= 0 && action < kNumActions, "action " << action << " is out of range");
  if (action == kStop) return state;
  return next_[state][action];
}

int NavGraph::Step(int state, int action) const {
  int next = Next(state, action);
  return next < 0 ? state : next;
}

Json NavGraph::ToJson() const {
  Json nodes = Json::array();
  for (const Node& n : nodes_) nodes.push_back({n.i, n.j});
  Json next = Json::array();
  for (const Transitions& row : next_) next.push_back(row);
  return Json{{"params", params_.ToJson()},
              {"origin", {origin_.x(), origin_.y()}},
              {"actions", {kActionNames[0], kActionNames[1], kActionNames[2], kActionNames[3],
                           kActionNames[4], kActionNames[5]}},
              {"nodes", nodes},
              {"next", next}};
}

NavGraph NavGraph::FromJson(const JsonField& field) {
  field.AllowOnly({"params", "origin", "actions", "nodes", "next"});
  GridParams params = GridParams::FromJson(field["params"]);
  Eigen::Vector2d origin(field["origin"][0].Number(), field["origin"][1].Number());
  JsonField nodes_field = field["nodes"];
  std::vector<Node> nodes(nodes_field.Size());
  for (size_t k = 0; k < nodes.size(); ++k) {
    nodes[k].i = nodes_field[k][0].Int();
    nodes[k].j = nodes_field[k][1].Int();
  }
  JsonField next_field = field["next"];
  MJNAV_CHECK(int64_t(nodes.size()) * params.views <= INT32_MAX,
              nodes_field.path() << ": too many nodes");
  size_t states = nodes.size() * params.views;
  if (next_field.Size() != states) {
    next_field.Fail("has " + std::to_string(next_field.Size()) + " rows, expected " +
                    std::to_string(states) + " (nodes x views)");
  }
  std::vector<Transitions> next(states);
  for (size_t s = 0; s < states; ++s) {
    JsonField row = next_field[s];
    if (row.Size() != kNumMoves) row.Fail("must have 6 entries");
    for (int a = 0; a < kNumMoves; ++a) {
      int to = row[a].Int();
      if (to < -1 || to >= static_cast<int>(states)) row[a].Fail("state out of range");
      next[s][a] = to;
    }
  }
  try {
    return NavGraph(params, origin, std::move(nodes), std::move(next));
  } catch (const Error& e) {
    field.Fail(e.what());
  }
}

NavGraph BuildLatticeGraph(const GridParams& params, const Eigen::Vector2d& origin, int ni,
                           int nj, const std::vector<uint8_t>& node_free,
                           const std::function<bool(const Eigen::Vector2d&,
                                                    const Eigen::Vector2d&)>& segment_clear) {
  MJNAV_CHECK(ni >= 0 && nj >= 0 && int64_t(ni) * nj <= kMaxLatticePoints,
              "lattice of " << ni << " x " << nj << " points is beyond the limit of "
                            << kMaxLatticePoints);
  MJNAV_CHECK(node_free.size() == size_t(ni) * nj, "lattice mask size mismatch");
  const int views = params.views;
  auto point = [&](int i, int j) { return Eigen::Vector2d(origin + params.cell * Eigen::Vector2d(i, j)); };
  auto is_free = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < ni && j < nj && node_free[j * ni + i] != 0;
  };
  // The distinct translation offsets used by any heading, and whether each move is open.
  std::vector<std::array<int, 2>> offsets;
  for (int h = 0; h < views; ++h)
    for (int a = kMoveForward; a <= kMoveRight; ++a) {
      auto off = TranslationOffset(views, h, a);
      if (std::find(offsets.begin(), offsets.end(), off) == offsets.end()) offsets.push_back(off);
    }
  std::vector<uint8_t> open(static_cast<size_t>(ni) * nj * 8, 0);
  auto octant_of = [](const std::array<int, 2>& off) {
    static constexpr int kDi[8] = {1, 1, 0, -1, -1, -1, 0, 1};
    static constexpr int kDj[8] = {0, 1, 1, 1, 0, -1, -1, -1};
    for (int o = 0; o < 8; ++o)
      if (kDi[o] == off[0] && kDj[o] == off[1]) return o;
    return -1;
  };
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      if (!is_free(i, j)) continue;
      for (const auto& off : offsets) {
        int ti = i + off[0], tj = j + off[1];
        if (is_free(ti, tj) && segment_clear(point(i, j), point(ti, tj)))
          open[(static_cast<size_t>(j) * ni + i) * 8 + octant_of(off)] = 1;
      }
    }
  // Largest connected component over open moves (ties: the one found first, row-major).
  std::vector<int> component(static_cast<size_t>(ni) * nj, -1);
  int best = -1, best_size = 0, num_components = 0;
  for (int start = 0; start < ni * nj; ++start) {
    if (!node_free[start] || component[start] >= 0) continue;
    int id = num_components++, size = 0;
    std::deque<int> queue{start};
    component[start] = id;
    while (!queue.empty()) {
      int c = queue.front();
      queue.pop_front();
      ++size;
      int i = c % ni, j = c / ni;
      for (const auto& off : offsets) {
        if (!open[static_cast<size_t>(c) * 8 + octant_of(off)]) continue;
        int t = (j + off[1]) * ni + (i + off[0]);
        if (component[t] < 0) {
          component[t] = id;
          queue.push_back(t);
        }
      }
    }
    if (size > best_size) {
      best = id;
      best_size = size;
    }
  }
  std::vector<NavGraph::Node> nodes;
  std::vector<int> node_of(static_cast<size_t>(ni) * nj, -1);
  for (int c = 0; c < ni * nj; ++c)
    if (component[c] == best && best >= 0) {
      node_of[c] = static_cast<int>(nodes.size());
      nodes.push_back({c % ni, c / ni});
    }
  std::vector<NavGraph::Transitions> next(nodes.size() * views);
  for (size_t n = 0; n < nodes.size(); ++n) {
    int i = nodes[n].i, j = nodes[n].j;
    for (int h = 0; h < views; ++h) {
      NavGraph::Transitions& row = next[n * views + h];
      for (int a = kMoveForward; a <= kMoveRight; ++a) {
        auto off = TranslationOffset(views, h, a);
        int c = j * ni + i;
        row[a] = -1;
        if (open[static_cast<size_t>(c) * 8 + octant_of(off)]) {
          int t = node_of[(j + off[1]) * ni + (i + off[0])];
          row[a] = static_cast<int>(t * views + h);
        }
      }
      row[kRotateCcw] = static_cast<int>(n * views + (h + 1) % views);
      row[kRotateCw] = static_cast<int>(n * views + (h + views - 1) % views);
    }
  }
  return NavGraph(params, origin, std::move(nodes), std::move(next));
}

}  // namespace mjnav
