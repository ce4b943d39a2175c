#pragma once
// Writes a SceneSpec as MJCF with its meshes beside it (meshes/*.obj), so MuJoCo's
// `simulate scene.xml` opens it and the renderer and grid read the same geometry.

#include <filesystem>
#include <map>
#include <string>

#include "scenes/catalog.h"
#include "scenes/mesh.h"
#include "scenes/model_library.h"
#include "scenes/scene_spec.h"

namespace mjnav::scenes {

/// A catalog model ready for the scene, at its catalog size.
struct PreparedModel {
  Mesh mesh;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  std::string slug;  ///< file-name-safe, unique in the scene
};

/// Loads (or takes from the cache) every model the spec's objects use, keyed by catalog id.
std::map<std::string, PreparedModel> PrepareModels(const SceneSpec& spec, const Catalog& catalog,
                                                   const ModelOptions& options);

/// Writes `dir/scene.xml` and `dir/meshes/`. `structure` is an imported scene's own mesh
/// (empty for generated scenes). Returns the paths written, relative to `dir`.
std::vector<std::string> WriteMjcf(const SceneSpec& spec,
                                   const std::map<std::string, PreparedModel>& models,
                                   const Mesh& structure, const std::filesystem::path& dir);

}  // namespace mjnav::scenes
