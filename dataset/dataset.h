#pragma once
// A scene's dataset in memory: its states (pose, name, transitions), the objects, the per-view
// object visibility, and optionally the views themselves. Files hold one scene each.

#include <array>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/nav_graph.h"
#include "dataset/views.h"

namespace mjnav::dataset {

struct ObjectRecord {
  int id = 0;
  std::string category;  ///< one of the scenes' categories, or "" when unknown
  std::string name;
  std::string catalog_id;
  std::string creator;
  std::string license;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< centre of the base, m
  double yaw_deg = 0;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();      ///< width, depth, height before yaw, m
};

/// How much of one object one view sees.
struct VisibilityRecord {
  int state = 0;
  int object = 0;
  float fraction = 0;                  ///< of the image's pixels
  std::array<int, 4> box = {0, 0, 0, 0};  ///< xmin, ymin, xmax, ymax, pixels, inclusive
  float mean_depth = 0;                ///< m over the object's pixels; NaN without depth
  bool target_candidate = false;       ///< clearly in view (TargetRule)
};

/// When a view is a target-view candidate for an object's category.
struct TargetRule {
  double min_fraction = 0.02;  ///< the object covers at least 2% of the image
  double max_distance = 3.0;   ///< m, mean depth over its pixels
  bool Accepts(float fraction, float mean_depth) const {
    return fraction >= min_fraction && mean_depth > 0 && mean_depth <= max_distance;
  }
};

struct Dataset {
  // Provenance and parameters (file attributes).
  std::string scene;             ///< scene name
  std::string scene_hash;        ///< of the scene folder's files, or of the imported scan
  std::string software_version;  ///< mjnav version that wrote it
  std::string source = "render"; ///< "render" or "avd"
  GridParams grid;               ///< cell, views K, camera height, fov
  int width = 0;                 ///< pixels, 0 without views
  int height = 0;
  Modalities modalities{false, false, false};  ///< which views the file holds
  TargetRule target_rule;

  // States, numbered 0..S-1 (node * K + heading for rendered scenes).
  std::vector<Eigen::Vector3d> position;  ///< camera position, m
  std::vector<double> heading_deg;        ///< azimuth, 0 = +x, counter-clockwise
  std::vector<int> node;
  std::vector<std::string> name;
  std::vector<std::array<int, kNumMoves>> next;  ///< destination per motion action, -1 collision
  std::vector<uint8_t> has_view;                 ///< 1 where views exist (AVD scans may lack some)

  // Nodes: floor positions; lattice coordinates for rendered scenes (empty for scans).
  std::vector<Eigen::Vector2d> node_position;
  std::vector<std::array<int, 2>> node_lattice;
  Eigen::Vector2d lattice_origin = Eigen::Vector2d::Zero();

  std::vector<ObjectRecord> objects;
  std::vector<VisibilityRecord> visibility;

  /// Views of every state, or empty when only the metadata was read.
  Views views;

  int num_states() const { return int(position.size()); }
  /// Category of every object id.
  std::map<int, std::string> ObjectCategories() const;
  int num_nodes() const { return int(node_position.size()); }
  /// Checks sizes and ranges; `where` names the file in errors.
  void Validate(const std::string& where) const;
};

/// The target-view candidates (TargetRule) of objects of `category`, sorted and unique: the goal
/// views of the cross-scene categories and of semantic goals.
std::vector<int> CategoryViews(const Dataset& data, const std::string& category);

/// The states of a lattice graph: camera at `camera_height` above each node, K headings.
void FillStatesFromGraph(const NavGraph& graph, Dataset& data);

/// The lattice graph of a rendered dataset (fails for scans without a lattice).
NavGraph LatticeGraphOf(const Dataset& data, const std::string& where);

}  // namespace mjnav::dataset
