// mjnav catalog list: the models of a catalog with category, size, triangles and licence.

#include <algorithm>
#include <array>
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
  // Columns as wide as their widest cell (in characters: names may be UTF-8).
  auto width = [](const std::string& text) {
    return static_cast<int>(std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; }));
  };
  auto pad = [&](const std::string& text, int w) { return text + std::string(std::max(0, w - width(text)), ' '); };
  std::vector<std::array<std::string, 4>> cells;
  std::array<int, 4> widths = {width("id"), width("category"), width("name"), width("size w x d x h (m)")};
  for (const auto* e : shown) {
    char size[64];
    std::snprintf(size, sizeof size, "%.2f x %.2f x %.2f", e->size.x(), e->size.y(), e->size.z());
    cells.push_back({e->id, e->category.empty() ? "-" : e->category, e->name, size});
    for (int c = 0; c < 4; ++c) widths[c] = std::max(widths[c], width(cells.back()[c]));
  }
  std::printf("%s  %s  %s  %s  %9s  %s\n", pad("id", widths[0]).c_str(), pad("category", widths[1]).c_str(),
              pad("name", widths[2]).c_str(), pad("size w x d x h (m)", widths[3]).c_str(), "triangles", "licence");
  for (size_t k = 0; k < shown.size(); ++k)
    std::printf("%s  %s  %s  %s  %9d  %s\n", pad(cells[k][0], widths[0]).c_str(), pad(cells[k][1], widths[1]).c_str(),
                pad(cells[k][2], widths[2]).c_str(), pad(cells[k][3], widths[3]).c_str(), triangles[k],
                shown[k]->license.c_str());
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
