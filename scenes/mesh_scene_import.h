#pragma once
// A whole apartment, house or room mesh (any assimp format, open meshes included) as a scene:
// the floor found by headroom (one storey of several), furniture split off as objects with
// categories, named parts dropped on request.

#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/nav_graph.h"
#include "scenes/floor_detection.h"
#include "scenes/mesh.h"

namespace mjnav::scenes {

struct MeshImportParams {
  /// The file's up axis: "y", "z", or "auto": y for glTF (y up by its specification) and IFC
  /// (assimp's IFC reader turns models y up), z for anything else.
  std::string up = "auto";
  double scale = 1.0;          ///< file units to metres
  int triangle_budget = 200000;
  double floor_z = std::numeric_limits<double>::quiet_NaN();  ///< m after up and scale; NaN: detect
  int storey = -1;             ///< floor level from the bottom; -1: the one of largest area
  std::string exclude;         ///< ECMAScript regex over node and material names: parts dropped
  std::string objects_file;    ///< --objects rules (imported_objects.h), "" for the built-in ones
  GridParams grid;
};

struct MeshImportResult {
  NavGraph graph;
  std::string up;                    ///< the up axis used
  std::vector<FloorLevel> floors;    ///< every level found (empty with floor_z given)
  double floor_z = 0;                ///< the floor used, m
  int excluded_parts = 0;
  int objects = 0;                   ///< parts split off as objects (on the storey used)
  int categorised = 0;               ///< of which with a category
  std::vector<std::pair<std::string, int>> blockers;  ///< node name, floor lattice points it blocks; most first
  std::vector<std::string> warnings;
  std::vector<std::string> hints;    ///< what to try (IFC door leaves and terrain still in)
};

/// "y" or "z" for `up` of `mesh_file` (resolving "auto" by the file's extension).
std::string ResolveUpAxis(const std::string& up, const std::filesystem::path& mesh_file);

/// A warning with a --scale to try when a model is implausibly large or small for a building
/// (its largest side, m), else "".
std::string ScaleWarning(double largest_side_m, double scale);

/// Imports `mesh_file` into the scene folder `out_dir` (written atomically).
MeshImportResult ImportMeshScene(const std::filesystem::path& mesh_file, const MeshImportParams& params,
                                 const std::filesystem::path& out_dir);

}  // namespace mjnav::scenes
