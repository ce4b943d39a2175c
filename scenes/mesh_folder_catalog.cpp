// A folder of user meshes (any format assimp reads) described by manifest.json.

#include "core/error.h"
#include "core/json_io.h"
#include "scenes/catalog.h"
#include "core/limits.h"
#include "scenes/category.h"
#include "scenes/mesh_import.h"
#include "scenes/zip_archive.h"

namespace fs = std::filesystem;

namespace mjnav::scenes {
namespace {

class MeshFolderCatalog : public Catalog {
 public:
  explicit MeshFolderCatalog(const fs::path& folder) : folder_(folder) {
    const fs::path manifest = folder / "manifest.json";
    const std::string file = manifest.string();
    Json doc = ReadJsonFile(manifest);
    JsonField root(doc, file);
    root.AllowOnly({"models"});
    JsonField models = root["models"];
    for (size_t k = 0; k < models.Size(); ++k) {
      JsonField m = models[k];
      m.AllowOnly({"id", "file", "name", "category", "size", "up", "elevation", "creator",
                   "license"});
      CatalogEntry e;
      e.id = m["id"].String();
      for (const CatalogEntry& other : entries_)
        if (other.id == e.id) m["id"].Fail("repeats id '" + e.id + "'");
      const std::string model_file = m["file"].String();
      if (model_file.empty() || model_file[0] == '/')
        m["file"].Fail("must be a path relative to the folder");
      e.model = SafeArchivePath(model_file, file + ": " + m["file"].path());
      e.name = m.Has("name") ? m["name"].String() : e.id;
      e.category = m["category"].String();
      if (!IsCategory(e.category)) m["category"].Fail("unknown category '" + e.category + "'");
      JsonField size = m["size"];
      if (size.Size() != 3) size.Fail("must be [width, depth, height] in metres");
      e.size = Eigen::Vector3d(size[0].NumberIn(1e-3, kMaxModelSize),
                               size[1].NumberIn(1e-3, kMaxModelSize),
                               size[2].NumberIn(1e-3, kMaxModelSize));
      if (m.Has("up")) {
        std::string up = m["up"].String();
        if (up != "y" && up != "z") m["up"].Fail("must be \"y\" or \"z\"");
        e.y_up = up == "y";
      }
      e.elevation = m.Has("elevation") ? m["elevation"].NumberIn(0, kMaxModelSize) : 0.0;
      e.creator = m.Has("creator") ? m["creator"].String() : "";
      e.license = m.Has("license") ? m["license"].String() : "";
      e.source = (folder / e.model).string();
      e.source_category = e.category;
      if (!fs::exists(e.source)) m["file"].Fail("no such file " + e.source);
      entries_.push_back(std::move(e));
    }
  }

  std::string name() const override { return folder_.string(); }
  Mesh LoadRaw(const CatalogEntry& entry) const override { return LoadMeshFile(entry.source); }
  std::string Fingerprint(const CatalogEntry& entry) const override {
    return FileFingerprint(entry.source);
  }

 private:
  fs::path folder_;
};

}  // namespace

std::unique_ptr<Catalog> OpenMeshFolderCatalog(const fs::path& folder) {
  return std::make_unique<MeshFolderCatalog>(folder);
}

}  // namespace mjnav::scenes
