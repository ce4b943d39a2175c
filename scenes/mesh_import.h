#pragma once
// Loading meshes with assimp: any format it reads, from disk or from inside a zip archive.

#include <cstddef>
#include <filesystem>
#include <string>

#include "scenes/mesh.h"

namespace mjnav::scenes {

class ZipArchive;

/// Guards against files that would be loaded blindly.
struct MeshLimits {
  size_t max_file_bytes = 128u << 20;  ///< a larger file is refused before parsing
  int max_triangles = 2'000'000;       ///< a model with more is refused (below it, simplified)
};

/// Loads a mesh file (OBJ, GLB, PLY, FBX, ...), split per material; lines and points are
/// dropped; node transforms are baked in. The error names the file.
Mesh LoadMeshFile(const std::filesystem::path& path, const MeshLimits& limits = {});

/// Loads a whole scene file keeping its structure: one part per scene node and material (the
/// node's name in MeshPart::node, its transform applied), faces with per-vertex colours (PLY)
/// split further by colour (quantised to 3 bits a channel, the part's colour the mean).
Mesh LoadMeshFileByNode(const std::filesystem::path& path, const MeshLimits& limits = {});

/// Loads model `entry` of a zip archive; its material files are read from the same archive.
Mesh LoadMeshFromArchive(const ZipArchive& zip, const std::string& entry,
                         const MeshLimits& limits = {});

/// Reduces the mesh to about `triangle_budget` triangles with meshoptimizer, sharing the budget
/// among parts by their triangle counts. Meshes within the budget are left as they are.
void SimplifyMesh(Mesh& mesh, int triangle_budget);

}  // namespace mjnav::scenes
