// The Sweet Home 3D furniture catalog: .sh3f zip archives read in-process.

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/limits.h"
#include "scenes/catalog.h"
#include "scenes/category.h"
#include "scenes/java_properties.h"
#include "scenes/mesh_import.h"
#include "scenes/zip_archive.h"

namespace fs = std::filesystem;

namespace mjnav::scenes {
namespace {

constexpr size_t kMaxNameLength = 200;

constexpr const char* kPropertiesEntry = "PluginFurnitureCatalog.properties";

class SweetHomeCatalog : public Catalog {
 public:
  SweetHomeCatalog(const std::vector<fs::path>& files, std::string name) : name_(std::move(name)) {
    for (const fs::path& file : files) {
      archives_.push_back(std::make_unique<ZipArchive>(file));
      ReadEntries(*archives_.back());
    }
  }

  std::string name() const override { return name_; }

  Mesh LoadRaw(const CatalogEntry& entry) const override {
    return LoadMeshFromArchive(ArchiveOf(entry), entry.model);
  }

  std::string Fingerprint(const CatalogEntry& entry) const override {
    return FileFingerprint(entry.source);
  }

 private:
  const ZipArchive& ArchiveOf(const CatalogEntry& entry) const {
    for (const auto& a : archives_)
      if (a->path().string() == entry.source) return *a;
    MJNAV_FAIL("catalog " << name_ << ": model '" << entry.id << "' has no archive");
  }

  void ReadEntries(const ZipArchive& zip) {
    const std::string file = zip.path().string();
    MJNAV_CHECK(zip.Has(kPropertiesEntry),
                file << ": not a Sweet Home 3D catalog (no " << kPropertiesEntry << ")");
    auto props = ParseJavaProperties(zip.Read(kPropertiesEntry, 16u << 20));
    auto get = [&](const std::string& key) -> const std::string* {
      auto it = props.find(key);
      return it == props.end() ? nullptr : &it->second;
    };
    auto number = [&](const std::string& key, double fallback) {
      const std::string* v = get(key);
      if (!v || v->empty()) return fallback;
      char* end = nullptr;
      double d = std::strtod(v->c_str(), &end);
      MJNAV_CHECK(end && *end == '\0' && std::isfinite(d),
                  file << ": " << key << ": '" << v->substr(0, 40) << "' is not a finite number");
      return d;
    };
    const std::string default_license = get("license") ? *get("license") : "";
    for (int n = 1;; ++n) {
      const std::string k = "#" + std::to_string(n);
      if (!get("name" + k)) break;
      CatalogEntry e;
      e.name = *get("name" + k);
      // Names are matched against the category patterns (std::regex recurses per character).
      MJNAV_CHECK(e.name.size() <= kMaxNameLength,
                  file << ": name" << k << ": longer than " << kMaxNameLength << " characters");
      e.id = get("id" + k) ? *get("id" + k) : fs::path(file).stem().string() + "#" + std::to_string(n);
      e.source_category = get("category" + k) ? *get("category" + k) : "";
      e.source = file;
      MJNAV_CHECK(get("model" + k), file << ": model" << k << ": missing");
      e.model = SafeArchivePath(*get("model" + k), file + ": model" + k);
      MJNAV_CHECK(zip.Has(e.model), file << ": model" << k << ": entry '" << e.model
                                         << "' is not in the archive");
      for (const char* dim : {"width", "depth", "height"}) {
        double cm = number(dim + k, -1);
        MJNAV_CHECK(cm > 0 && cm <= kMaxModelSize * 100,
                    file << ": " << dim << k << ": must be a size in (0, " << kMaxModelSize * 100
                         << "] cm, got " << cm);
      }
      e.size = Eigen::Vector3d(number("width" + k, 0), number("depth" + k, 0),
                               number("height" + k, 0)) / 100.0;
      e.elevation = number("elevation" + k, 0) / 100.0;
      MJNAV_CHECK(std::abs(e.elevation) <= kMaxModelSize,
                  file << ": elevation" << k << ": beyond " << kMaxModelSize << " m");
      e.door_or_window = get("doorOrWindow" + k) && *get("doorOrWindow" + k) == "true";
      if (const std::string* rot = get("modelRotation" + k)) {
        std::istringstream in(*rot);
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) {
            MJNAV_CHECK(static_cast<bool>(in >> e.model_rotation(r, c)) &&
                            std::isfinite(e.model_rotation(r, c)),
                        file << ": modelRotation" << k << ": needs 9 finite numbers");
          }
      }
      e.creator = get("creator" + k) ? *get("creator" + k) : "";
      e.license = get("license" + k) ? *get("license" + k) : default_license;
      e.category = MapSweetHomeCategory(e.name, e.source_category, e.door_or_window);
      entries_.push_back(std::move(e));
    }
    MJNAV_CHECK(!entries_.empty(), file << ": catalog has no furniture entries");
  }

  std::string name_;
  std::vector<std::unique_ptr<ZipArchive>> archives_;
};

}  // namespace

std::unique_ptr<Catalog> OpenSweetHomeCatalog(const std::vector<fs::path>& files,
                                              std::string name) {
  return std::make_unique<SweetHomeCatalog>(files, std::move(name));
}

}  // namespace mjnav::scenes
