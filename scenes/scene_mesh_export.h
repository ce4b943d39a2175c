#pragma once
// A scene's geometry as one mesh file other tools load: every visible geom of the compiled
// MuJoCo model, triangulated in world coordinates with its colour, written by assimp's exporter.
// glTF is y up by specification: our (x, y, z) becomes its (x, z, -y), Habitat's frame too.

#include <filesystem>
#include <string>

#include <mujoco/mujoco.h>

#include "scenes/mesh.h"

namespace mjnav::scenes {

/// The triangles of every geom of `model` drawn in geom groups 0..2 (MuJoCo's visible ones),
/// posed by `data`, one part per colour.
Mesh ModelMesh(const mjModel* model, const mjData* data);

/// Writes `mesh` (z up) as `path` in assimp's export `format` ("glb2": glTF 2 binary, y up),
/// atomically. The error names the file.
void ExportMeshFile(const Mesh& mesh, const std::string& format, const std::filesystem::path& path);

}  // namespace mjnav::scenes
