// mjnav catalog list: the models of a catalog with category, size, triangles and licence.

#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "core/error.h"
#include "core/progress.h"
#include "scenes/catalog.h"
#include "scenes/category.h"
#include "scenes/model_library.h"

namespace mjnav::cli {
namespace {

struct CatalogListOptions {
  std::string catalog = "sweethome3d";
  std::string category;
  bool all = false;
};

void RunCatalogList(const CatalogListOptions& opt) {
  MJNAV_CHECK(opt.category.empty() || scenes::IsCategory(opt.category),
              "--category " << opt.category << ": unknown category");
  auto catalog = scenes::OpenCatalog(opt.catalog);
  std::vector<const scenes::CatalogEntry*> shown;
  for (const auto& e : catalog->entries()) {
    if (!opt.category.empty() && e.category != opt.category) continue;
    if (opt.category.empty() && !opt.all && e.category.empty()) continue;
    shown.push_back(&e);
  }
  scenes::ModelOptions models;
  models.cache_dir = scenes::DefaultCacheDir();
  std::vector<int> triangles;
  {
    ProgressBar bar("counting triangles", static_cast<int64_t>(shown.size()), "models");
    for (const auto* e : shown) {
      triangles.push_back(scenes::RawTriangleCount(*catalog, *e, models));
      bar.Add();
    }
    bar.Finish();
  }
  std::printf("%-26s %-13s %-32s %-20s %9s  %s\n", "id", "category", "name", "size w x d x h (m)",
              "triangles", "licence");
  for (size_t k = 0; k < shown.size(); ++k) {
    const auto& e = *shown[k];
    char size[64];
    std::snprintf(size, sizeof size, "%.2f x %.2f x %.2f", e.size.x(), e.size.y(), e.size.z());
    std::printf("%-26s %-13s %-32s %-20s %9d  %s\n", e.id.c_str(),
                e.category.empty() ? "-" : e.category.c_str(), e.name.c_str(), size, triangles[k],
                e.license.c_str());
  }
  std::printf("%zu models\n", shown.size());
}

}  // namespace

void SetupCatalogCommand(CLI::App& app) {
  CLI::App* catalog = app.add_subcommand("catalog", "Inspect asset catalogs");
  catalog->require_subcommand(1);
  auto opt = std::make_shared<CatalogListOptions>();
  CLI::App* list = catalog->add_subcommand(
      "list", "List models with category, size (m), triangle count and licence");
  list->add_option("--catalog", opt->catalog,
                   "sweethome3d (the Debian sweethome3d-furniture package), primitives (built-in "
                   "boxes), or a PATH: a .sh3f file, a folder of .sh3f files, or a folder of "
                   "meshes with manifest.json")
      ->capture_default_str();
  list->add_option("--category", opt->category,
                   "only models of this category (Table, Exit, Couch, Refrigerator, Sink, "
                   "Microwave, TV, Bed, Chair, Toilet, Bathtub, Cabinet, Stove, Desk, Plant)");
  list->add_flag("--all", opt->all, "also list models that map to no category");
  list->callback([opt] { RunCatalogList(*opt); });
}

}  // namespace mjnav::cli
