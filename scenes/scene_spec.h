#pragma once
// SceneSpec: everything a scene is made of, as written to scene.json. The MJCF, the meshes
// and the navigation grid are all derived from it (plus the catalog it names).

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/json_io.h"
#include "core/nav_graph.h"
#include "scenes/mesh.h"

namespace mjnav::scenes {

/// Axis-aligned rectangle in the floor plane, metres.
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double depth() const { return y1 - y0; }
  double area() const { return width() * depth(); }
  bool Contains(double x, double y, double margin = 0) const {
    return x >= x0 + margin && x <= x1 - margin && y >= y0 + margin && y <= y1 - margin;
  }
  bool Overlaps(const Rect& o, double gap = 0) const {
    return x0 < o.x1 + gap && o.x0 < x1 + gap && y0 < o.y1 + gap && o.y0 < y1 + gap;
  }
  /// Distance from a point to the rectangle (0 inside).
  double Distance(const Eigen::Vector2d& p) const {
    double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
    double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
    return std::hypot(dx, dy);
  }
};

struct Room {
  int id = 0;
  std::string type;  ///< kitchen, living_room, bedroom, bathroom, hallway
  Rect rect;
  Rgba floor_color = {0.8f, 0.8f, 0.8f, 1.f};
  Rgba wall_color = {0.9f, 0.9f, 0.9f, 1.f};
};

/// One wall box: a straight segment with thickness and height, coloured by the room it faces.
struct Wall {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  ///< centreline start
  Eigen::Vector2d b = Eigen::Vector2d::Zero();  ///< centreline end
  double thickness = 0.05;
  double height = 2.5;
  double base = 0;  ///< bottom above the floor, m (the lintel over a window; 0 for most walls)
  int room = -1;  ///< room it faces, -1 for the outside
  Rgba color = {0.9f, 0.9f, 0.9f, 1.f};

  /// The wall's outline in the floor plane: a, b on one face, then back along the other.
  std::array<Eigen::Vector2d, 4> Corners() const {
    const Eigen::Vector2d d = (b - a).normalized(), n(-d.y() * thickness / 2, d.x() * thickness / 2);
    return {a + n, b + n, b - n, a - n};
  }
};

/// Whether a wall stands in the agent's way: it reaches into the band from the step height to
/// the agent's height. A lintel over a door or a window does not; plans leave it out, so a
/// doorway shows as the gap it is.
inline bool BlocksAgent(const Wall& w, const GridParams& grid) {
  return w.base < grid.agent_height && w.base + w.height > grid.step_height;
}

/// A door opening in a wall; `rooms[1]` is -1 for the exterior door.
struct Door {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  bool along_x = true;  ///< the wall runs along x (the opening spans x)
  double width = 1.0;
  double height = 2.1;
  int rooms[2] = {-1, -1};
  bool exterior = false;
};

/// A window opening in an exterior wall, from `sill` to `top` above the floor; what is
/// seen through it is a bright "outside" backdrop (scenes with style "realistic").
struct Window {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< on the wall line
  bool along_x = true;  ///< the wall runs along x (the opening spans x)
  double width = 1.2;
  double sill = 0.9;
  double top = 2.1;
  int room = -1;                                       ///< room it lights
  Eigen::Vector2d outward = Eigen::Vector2d::Zero();  ///< unit normal towards the outside
};

/// How a generated scene looks. "flat": material colours, a headlight and a sun, no ceilings
/// (the look before styles existed, kept so older datasets stay reproducible). "realistic": ceilings,
/// windows, tileable floor and wall textures, the models' own textures and a light per room.
inline constexpr const char* kStyleFlat = "flat";
inline constexpr const char* kStyleRealistic = "realistic";

struct SceneObject {
  int id = 0;
  std::string category;
  std::string catalog_id;
  std::string name;
  int room = -1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< centre of the base, m
  double yaw_deg = 0;                                   ///< the model's front (+y) turned by yaw
  Eigen::Vector3d size = Eigen::Vector3d::Ones();       ///< width, depth, height before yaw, m
  int support = -1;                                     ///< object it stands on, or -1
  std::string creator;
  std::string license;

  /// Width and depth in the floor plane after yaw (a multiple of 90 degrees).
  Eigen::Vector2d FootprintSize() const;
  /// Axis-aligned footprint.
  Rect Footprint() const;
};

/// Where a scene's geometry came from when it was imported from one mesh.
struct ImportedMesh {
  std::string file;        ///< source path as given
  std::string up = "z";    ///< "y" or "z"
  double scale = 1.0;
  double floor_z = 0.0;    ///< detected floor height in the source, after up and scale
  int storey = -1;         ///< the floor level asked for (--storey), -1: the largest or --floor-z
  std::string exclude;     ///< --exclude pattern of the parts dropped
  std::string objects_file;  ///< --objects rules, "" for the built-in ones
};

struct SceneSpec {
  std::string name;
  std::string kind = "house";  ///< house, kitchen, living_room, bedroom, bathroom, imported
  uint64_t seed = 0;
  std::string catalog = "sweethome3d";
  std::string style = kStyleFlat;  ///< kStyleFlat or kStyleRealistic
  int triangle_budget = 1500;
  GridParams grid;
  double wall_height = 2.5;
  std::vector<Room> rooms;
  std::vector<Wall> walls;
  std::vector<Door> doors;
  std::vector<Window> windows;
  std::vector<SceneObject> objects;
  bool has_import = false;
  ImportedMesh import;

  /// Bounds of all rooms, walls and objects in the floor plane.
  Rect Bounds() const;
  bool realistic() const { return style == kStyleRealistic; }
  Json ToJson() const;
  /// Reads and validates scene.json; every problem names `file` and the field.
  static SceneSpec FromJson(const Json& j, const std::string& file);
};

SceneSpec ReadSceneSpec(const std::filesystem::path& file);

}  // namespace mjnav::scenes
