#include "scenes/catalog.h"

#include <algorithm>

#include "core/error.h"

namespace fs = std::filesystem;

namespace mjnav::scenes {

const CatalogEntry& Catalog::Find(const std::string& id) const {
  for (const CatalogEntry& e : entries_)
    if (e.id == id) return e;
  MJNAV_FAIL("catalog " << name() << ": no model with id '" << id << "'");
}

std::vector<const CatalogEntry*> Catalog::OfCategory(const std::string& category) const {
  std::vector<const CatalogEntry*> out;
  for (const CatalogEntry& e : entries_)
    if (e.category == category) out.push_back(&e);
  return out;
}

std::string FileFingerprint(const std::string& path) {
  std::error_code ec;
  auto size = fs::file_size(path, ec);
  auto time = fs::last_write_time(path, ec).time_since_epoch().count();
  return path + ":" + std::to_string(size) + ":" + std::to_string(time);
}

fs::path SweetHomeFurnitureDir() { return "/usr/share/sweethome3d/furniture"; }

namespace {

std::vector<fs::path> Sh3fFilesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(dir, ec))
    if (item.path().extension() == ".sh3f") files.push_back(item.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::unique_ptr<Catalog> OpenCatalog(const std::string& spec) {
  if (spec == "primitives") return OpenPrimitiveCatalog();
  if (spec == "sweethome3d") {
    auto files = Sh3fFilesIn(SweetHomeFurnitureDir());
    MJNAV_CHECK(!files.empty(), "--catalog sweethome3d: no .sh3f files in "
                                    << SweetHomeFurnitureDir().string()
                                    << " (install the Debian package sweethome3d-furniture)");
    return OpenSweetHomeCatalog(files, "sweethome3d");
  }
  fs::path path(spec);
  MJNAV_CHECK(fs::exists(path), "--catalog " << spec
                                             << ": no such catalog (use sweethome3d, "
                                                "primitives, a .sh3f file or a folder)");
  if (fs::is_regular_file(path)) return OpenSweetHomeCatalog({path}, spec);
  if (fs::exists(path / "manifest.json")) return OpenMeshFolderCatalog(path);
  auto files = Sh3fFilesIn(path);
  MJNAV_CHECK(!files.empty(),
              "--catalog " << spec << ": folder has neither manifest.json nor .sh3f files");
  return OpenSweetHomeCatalog(files, spec);
}

}  // namespace mjnav::scenes
