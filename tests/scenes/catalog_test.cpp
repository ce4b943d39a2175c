#include "scenes/catalog.h"

#include <catch2/catch.hpp>

#include <set>

#include "core/json_io.h"
#include "scenes/category.h"
#include "scenes/model_library.h"
#include "test_util.h"

using namespace mjnav;
using namespace mjnav::scenes;

TEST_CASE("the real Sweet Home 3D catalog parses with sizes, creators and licences", "[scenes]") {
  auto catalog = OpenCatalog("sweethome3d");
  const auto& entries = catalog->entries();
  CHECK(entries.size() >= 800);
  std::set<std::string> categories, ids;
  for (const CatalogEntry& e : entries) {
    CHECK(e.size.minCoeff() > 0);
    CHECK(e.size.maxCoeff() < 30);
    CHECK_FALSE(e.license.empty());
    CHECK(e.model.front() != '/');
    ids.insert(e.id);
    if (!e.category.empty()) categories.insert(e.category);
  }
  CHECK(ids.size() == entries.size());
  for (const char* c : {"Table", "Exit", "Couch", "Refrigerator", "Sink", "Microwave", "TV", "Bed",
                        "Chair", "Toilet", "Bathtub", "Cabinet"})
    CHECK(categories.count(c) == 1);
  const CatalogEntry& basin = catalog->Find("Scopia#bathroom3");
  CHECK(basin.name == "Washbasin");
  CHECK(basin.category == "Sink");
  CHECK(basin.size.x() == Approx(0.719));
  CHECK(basin.elevation == Approx(0.42));
  CHECK(basin.creator == "Scopia");
  CHECK(basin.license.find("Creative Commons") != std::string::npos);
  REQUIRE_THROWS_WITH(catalog->Find("nope"), Catch::Contains("no model with id 'nope'"));
}

TEST_CASE("catalog models load from the zip, fitted to their catalog size", "[scenes]") {
  auto catalog = OpenCatalog("sweethome3d");
  const CatalogEntry& fridge = catalog->Find("Blend Swap CC-0#refrigerator");
  Mesh raw = catalog->LoadRaw(fridge);
  CHECK(raw.num_triangles() > 1000);
  CHECK(raw.parts.size() >= 2);  // split per material, each with its diffuse colour
  ModelOptions options;          // no cache: exercise the real path
  options.triangle_budget = 800;
  Mesh model = LoadModel(*catalog, fridge, options);
  CHECK(model.num_triangles() <= 1600);  // close to the budget (plus back faces of flat parts)
  auto [lo, hi] = model.Bounds();
  Eigen::Vector3f extent = hi - lo;
  CHECK(extent.x() == Approx(fridge.size.x()).epsilon(0.01));
  CHECK(extent.y() == Approx(fridge.size.y()).epsilon(0.01));
  CHECK(extent.z() == Approx(fridge.size.z()).epsilon(0.01));
  CHECK(lo.z() == Approx(0).margin(1e-4));
}

TEST_CASE("primitive catalog covers every category", "[scenes]") {
  auto catalog = OpenCatalog("primitives");
  for (const std::string& c : Categories()) CHECK(catalog->OfCategory(c).size() == 1);
}

TEST_CASE("mesh folder manifests are checked field by field", "[scenes]") {
  auto dir = testing::FreshDir("manifest");
  WriteFileAtomic(dir / "box.obj",
                  "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                  "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
                  "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  auto write = [&](const std::string& json) { WriteFileAtomic(dir / "manifest.json", json); };
  write(R"({"models": [{"id": "crate", "file": "box.obj", "category": "Cabinet", "size": [0.8, 0.4, 0.9], "up": "z"}]})");
  auto catalog = OpenCatalog(dir.string());
  REQUIRE(catalog->entries().size() == 1);
  CHECK(LoadModel(*catalog, catalog->entries()[0], {}).num_triangles() == 12);
  const std::string m = (dir / "manifest.json").string();
  write(R"({"models": [{"id": "crate", "file": "box.obj", "category": "Cabinet", "size": [0.8, -0.4, 0.9], "colour": 1}]})");
  REQUIRE_THROWS_WITH(OpenCatalog(dir.string()), m + ": models[0].colour: unknown field");
  write(R"({"models": [{"id": "crate", "file": "box.obj", "category": "Cabinet", "size": [0.8, -0.4, 0.9]}]})");
  REQUIRE_THROWS_WITH(OpenCatalog(dir.string()), m + ": models[0].size[1]: must be in [0.001, 100], got -0.4");
  write(R"({"models": [{"id": "crate", "file": "../box.obj", "category": "Cabinet", "size": [1, 1, 1]}]})");
  REQUIRE_THROWS_WITH(OpenCatalog(dir.string()), Catch::Contains("escapes the archive"));
  write(R"({"models": [{"id": "crate", "file": "/etc/passwd", "category": "Cabinet", "size": [1, 1, 1]}]})");
  REQUIRE_THROWS_WITH(OpenCatalog(dir.string()), m + ": models[0].file: must be a path relative to the folder");
  write(R"({"models": [{"id": "crate", "file": "box.obj", "category": "Spaceship", "size": [1, 1, 1]}]})");
  REQUIRE_THROWS_WITH(OpenCatalog(dir.string()), m + ": models[0].category: unknown category 'Spaceship'");
  std::filesystem::remove_all(dir);
}
