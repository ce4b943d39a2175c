#pragma once
// The navigation graph: lattice nodes, K headings per node, the 6 motion actions and `stop`
// (DESIGN.md section 3), shortest paths in actions and geodesic distances in metres.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/json_io.h"

namespace mjnav {

/// The 7 actions, in this order everywhere (files, model outputs, tables).
enum Action : int {
  kMoveForward = 0,
  kMoveBack = 1,
  kMoveLeft = 2,
  kMoveRight = 3,
  kRotateCcw = 4,
  kRotateCw = 5,
  kStop = 6,
};
constexpr int kNumActions = 7;
/// Actions that change the state (all but stop): the columns of the transition table.
constexpr int kNumMoves = 6;

/// "move_forward", ..., "stop".
const char* ActionName(int action);

/// Lattice and agent parameters shared by the grid, the renderer and the benchmark.
struct GridParams {
  double cell = 0.5;           ///< lattice pitch, m, in [0.25, 0.5]
  int views = 4;               ///< headings per node K, one of 4, 6, 8, 12
  double agent_radius = 0.2;   ///< m; a node is navigable when this cylinder touches nothing
  double agent_height = 1.5;   ///< m; height of that cylinder (must hold the camera)
  double step_height = 0.05;   ///< m; geometry lower than this above the floor is stepped over
  double camera_height = 1.2;  ///< m above the floor
  double fov_deg = 90.0;       ///< horizontal and vertical field of view, degrees

  /// Throws naming the field and the bad value.
  void Validate() const;
  Json ToJson() const;
  static GridParams FromJson(const JsonField& field);
};

/// Lattice offset (di, dj) of translation `action` (kMoveForward..kMoveRight) at `heading`:
/// the 8-neighbour whose direction is nearest to heading + 0, 180, +90, -90 degrees.
std::array<int, 2> TranslationOffset(int views, int heading, int action);

/// States are (node, heading) pairs, numbered node * K + heading.
class NavGraph {
 public:
  struct Node {
    int i = 0;  ///< lattice column: x = origin.x + i * cell
    int j = 0;  ///< lattice row: y = origin.y + j * cell
  };
  using Transitions = std::array<int, kNumMoves>;

  NavGraph() = default;
  /// `next[s][a]` is the state reached by move `a` from `s`, or -1 for a collision.
  NavGraph(GridParams params, Eigen::Vector2d origin, std::vector<Node> nodes,
           std::vector<Transitions> next);

  const GridParams& params() const { return params_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  int views() const { return params_.views; }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int num_states() const { return num_nodes() * views(); }
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Transitions>& transitions() const { return next_; }

  int StateOf(int node, int heading) const { return node * views() + heading; }
  int NodeOf(int state) const { return state / views(); }
  int HeadingOf(int state) const { return state % views(); }
  double HeadingDeg(int heading) const { return 360.0 * heading / views(); }
  Eigen::Vector2d NodePosition(int node) const;
  /// Node at lattice (i, j), or -1.
  int FindNode(int i, int j) const;

  /// The state after `action`, or -1 when a translation collides; stop keeps the state.
  int Next(int state, int action) const;
  /// Like Next, but a collision keeps the state (the agent stays).
  int Step(int state, int action) const;

  Json ToJson() const;
  /// Reads what ToJson wrote; checks sizes and ranges, naming the field.
  static NavGraph FromJson(const JsonField& field);

 private:
  GridParams params_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  std::vector<Node> nodes_;
  std::vector<Transitions> next_;
  std::vector<int> node_index_;  // dense (i, j) -> node over the nodes' bounding box
  int min_i_ = 0, min_j_ = 0, span_i_ = 0, span_j_ = 0;
};

/// Builds a graph on an ni x nj lattice: `node_free[j * ni + i]` marks navigable points and
/// `segment_clear(a, b)` says whether the straight move between two navigable points is free.
/// Only the largest connected component is kept.
NavGraph BuildLatticeGraph(const GridParams& params, const Eigen::Vector2d& origin, int ni,
                           int nj, const std::vector<uint8_t>& node_free,
                           const std::function<bool(const Eigen::Vector2d&,
                                                    const Eigen::Vector2d&)>& segment_clear);

}  // namespace mjnav
