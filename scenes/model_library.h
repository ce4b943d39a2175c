#pragma once
// Catalog models made ready for a scene: oriented z-up with the front towards +y, centred,
// standing on z = 0, scaled to the catalog size and simplified to a triangle budget.
// Results are cached on disk, so a house is fast to build once its models were seen.

#include <filesystem>

#include "scenes/catalog.h"
#include "scenes/mesh_import.h"

namespace mjnav::scenes {

struct ModelOptions {
  int triangle_budget = 1500;      ///< per model, for fast 64x64 rendering
  std::filesystem::path cache_dir;  ///< empty: no cache
  /// Keep the models' textures and texture coordinates (style "realistic"); without them a
  /// model is processed exactly as before textures were read, so flat scenes keep their bytes.
  bool textured = false;
};

/// $MJNAV_CACHE_DIR, else $XDG_CACHE_HOME/mjnav, else ~/.cache/mjnav.
std::filesystem::path DefaultCacheDir();

/// The processed model of `entry`, at its catalog size.
Mesh LoadModel(const Catalog& catalog, const CatalogEntry& entry, const ModelOptions& options);

/// Triangles of the model as stored (before simplification); cached like LoadModel.
int RawTriangleCount(const Catalog& catalog, const CatalogEntry& entry,
                     const ModelOptions& options);

/// Orients (model rotation, then y-up to z-up) and scales `mesh` so its bounding box is
/// `size` (width x, depth y, height z), centred in x and y, with its base at z = 0.
void FitToBox(Mesh& mesh, const CatalogEntry& entry, const Eigen::Vector3d& size);

}  // namespace mjnav::scenes
