#pragma once
// Asset catalogs: the Sweet Home 3D furniture library, a folder of user meshes with a JSON
// manifest, and built-in primitives (boxes, for tests).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scenes/mesh.h"

namespace mjnav::scenes {

struct CatalogEntry {
  std::string id;               ///< unique in its catalog, e.g. "Scopia#bathroom3"
  std::string name;             ///< human name, e.g. "Washbasin"
  std::string category;         ///< one of Categories(), or "" when it is none of ours
  std::string source_category;  ///< the catalog's own category ("Bathroom")
  std::string source;           ///< file or folder the model comes from
  std::string model;            ///< model path inside the source
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  ///< width (x), depth (y), height (z), m
  double elevation = 0.0;       ///< m above the floor where it stands
  bool door_or_window = false;
  bool y_up = true;             ///< the model file is y-up (converted with YUpToZUp)
  Eigen::Matrix3d model_rotation = Eigen::Matrix3d::Identity();  ///< applied first, file frame
  std::string creator;
  std::string license;
};

class Catalog {
 public:
  virtual ~Catalog() = default;
  /// "sweethome3d", "primitives" or the folder's path.
  virtual std::string name() const = 0;
  /// The model file as stored (file frame, file units).
  virtual Mesh LoadRaw(const CatalogEntry& entry) const = 0;
  /// Changes whenever the entry's source file changes (keys the mesh cache).
  virtual std::string Fingerprint(const CatalogEntry& entry) const = 0;

  const std::vector<CatalogEntry>& entries() const { return entries_; }
  /// The entry with this id; the error names the catalog and the id.
  const CatalogEntry& Find(const std::string& id) const;
  /// Entries of one category, in catalog order.
  std::vector<const CatalogEntry*> OfCategory(const std::string& category) const;

 protected:
  std::vector<CatalogEntry> entries_;
};

/// "path:size:mtime" of a file: changes whenever the file does (for Catalog::Fingerprint).
std::string FileFingerprint(const std::string& path);

/// Where Debian's sweethome3d-furniture package puts its catalogs.
std::filesystem::path SweetHomeFurnitureDir();

/// Opens "sweethome3d" (every .sh3f of the Debian package), "primitives", or a PATH: a .sh3f
/// file, a folder of .sh3f files, or a folder of meshes with a manifest.json.
std::unique_ptr<Catalog> OpenCatalog(const std::string& spec);

std::unique_ptr<Catalog> OpenSweetHomeCatalog(const std::vector<std::filesystem::path>& files,
                                              std::string name);
/// The manifest: {"models": [{"id", "file", "category", "size": [w, d, h] (m),
/// optional "name", "up" ("y"|"z"), "elevation", "creator", "license"}]}.
std::unique_ptr<Catalog> OpenMeshFolderCatalog(const std::filesystem::path& folder);
std::unique_ptr<Catalog> OpenPrimitiveCatalog();

}  // namespace mjnav::scenes
