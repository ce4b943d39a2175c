#pragma once
// The floors, walls, ceilings, lamps and window backdrops of a generated house in the
// realistic style, as MJCF text plus the meshes and textures it refers to. (The flat style
// writes plain coloured boxes, in mjcf_writer.cpp.)

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "scenes/mesh.h"
#include "scenes/scene_spec.h"

namespace mjnav::scenes {

struct RealisticStructure {
  std::string assets;  ///< <texture>, <material> and <mesh> lines
  std::string lights;  ///< a lamp per room
  std::string geoms;   ///< worldbody geoms
  /// Meshes to write as meshes/<name>.obj: each room's walls in one textured mesh.
  std::vector<std::pair<std::string, MeshPart>> meshes;
};

/// Walls become one mesh per room (and one for the outer faces), with texture coordinates in
/// metres of wall, so a room costs the renderer one wall geom however many pieces its windows
/// and doors cut. Ceilings and lamps are in geom group 3, which MuJoCo's simulate hides by
/// default, so it still shows the house from above.
RealisticStructure BuildRealisticStructure(const SceneSpec& spec);

/// Writes the surface textures into `dir/textures/`; returns the paths written, relative to dir.
std::vector<std::string> WriteSurfaceTextures(const std::filesystem::path& dir);

}  // namespace mjnav::scenes
