#pragma once
// A whole apartment or room mesh (any assimp format, open meshes included) as a scene.

#include <filesystem>
#include <string>

#include "core/nav_graph.h"
#include "scenes/mesh.h"

namespace mjnav::scenes {

struct MeshImportParams {
  std::string up = "z";        ///< the file's up axis: "y" or "z"
  double scale = 1.0;          ///< file units to metres
  int triangle_budget = 200000;
  GridParams grid;
};

/// Height of the floor: the lowest horizontal surface holding at least 30% of the area of
/// the largest horizontal surface (2 cm bins, either facing, so open meshes work).
double DetectFloorHeight(const Mesh& mesh);

/// Imports `mesh_file` into the scene folder `out_dir` (written atomically). Returns the
/// number of navigable nodes.
NavGraph ImportMeshScene(const std::filesystem::path& mesh_file, const MeshImportParams& params,
                         const std::filesystem::path& out_dir);

}  // namespace mjnav::scenes
