#include "scenes/zip_archive.h"

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "scenes/catalog.h"
#include "scenes/mesh_import.h"
#include "test_util.h"

using namespace mjnav;
using namespace mjnav::scenes;

namespace {

const char* kBoxObj =
    "mtllib box.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\n"
    "v 0 1 1\nf 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\n"
    "f 3 8 7\nf 4 1 5\nf 4 5 8\n";

std::string Properties(const std::string& model_path) {
  return "license=CC0\nid#1=test#box\nname#1=Lower cabinet\ncategory#1=Kitchen\nmodel#1=" +
         model_path + "\nwidth#1=80\ndepth#1=40\nheight#1=90\ncreator#1=me\n";
}

}  // namespace

TEST_CASE("archive paths that could escape are refused", "[scenes]") {
  CHECK(SafeArchivePath("/scopia/bed1/bed1.obj", "ctx") == "scopia/bed1/bed1.obj");
  REQUIRE_THROWS_WITH(SafeArchivePath("/a/../../etc/passwd", "x.sh3f: model#3"),
                      "x.sh3f: model#3: path '/a/../../etc/passwd' escapes the archive (contains '..')");
  REQUIRE_THROWS_WITH(SafeArchivePath("//etc/passwd", "c"), Catch::Contains("is absolute"));
  REQUIRE_THROWS_WITH(SafeArchivePath("C:/x.obj", "c"), Catch::Contains("drive or URL"));
  REQUIRE_THROWS_WITH(SafeArchivePath("a\\..\\b", "c"), Catch::Contains("backslash"));
}

TEST_CASE("a hand-made .sh3f loads with its MTL colour from inside the zip", "[scenes]") {
  auto dir = testing::FreshDir("sh3f_ok");
  testing::MakeZip(dir / "ok.sh3f", {{"PluginFurnitureCatalog.properties", Properties("/box/box.obj")},
                                     {"box/box.obj", kBoxObj},
                                     {"box/box.mtl", "newmtl red\nKd 0.9 0.1 0.1\n"}});
  auto catalog = OpenCatalog((dir / "ok.sh3f").string());
  REQUIRE(catalog->entries().size() == 1);
  const CatalogEntry& e = catalog->entries()[0];
  CHECK(e.category == "Cabinet");
  CHECK(e.license == "CC0");
  Mesh mesh = catalog->LoadRaw(e);
  CHECK(mesh.num_triangles() == 12);
  REQUIRE(mesh.parts.size() == 1);
  CHECK(mesh.parts[0].color[0] == Approx(0.9f));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a model path escaping the archive is refused", "[scenes]") {
  auto dir = testing::FreshDir("sh3f_escape");
  testing::MakeZip(dir / "evil.sh3f", {{"PluginFurnitureCatalog.properties", Properties("/../outside.obj")},
                                       {"box/box.obj", kBoxObj}});
  REQUIRE_THROWS_WITH(OpenCatalog((dir / "evil.sh3f").string()),
                      Catch::Contains("evil.sh3f: model#1: path '/../outside.obj' escapes the archive"));
  testing::MakeZip(dir / "entry.sh3f", {{"PluginFurnitureCatalog.properties", Properties("/box/box.obj")},
                                        {"box/box.obj", kBoxObj},
                                        {"../../evil.obj", kBoxObj}});
  REQUIRE_THROWS_WITH(OpenCatalog((dir / "entry.sh3f").string()),
                      Catch::Contains("entry '../../evil.obj' is absolute or escapes the archive"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a truncated or missing .sh3f gives one clear error", "[scenes]") {
  auto dir = testing::FreshDir("sh3f_truncated");
  testing::MakeZip(dir / "full.sh3f", {{"PluginFurnitureCatalog.properties", Properties("/box/box.obj")},
                                       {"box/box.obj", kBoxObj}});
  std::string bytes = ReadFile(dir / "full.sh3f");
  WriteFileAtomic(dir / "cut.sh3f", bytes.substr(0, bytes.size() / 2));
  REQUIRE_THROWS_WITH(OpenCatalog((dir / "cut.sh3f").string()),
                      Catch::StartsWith((dir / "cut.sh3f").string() + ": not a readable zip archive"));
  REQUIRE_THROWS_WITH(OpenCatalog((dir / "none.sh3f").string()), Catch::Contains("no such catalog"));
  testing::MakeZip(dir / "nomodel.sh3f", {{"PluginFurnitureCatalog.properties", Properties("/box/missing.obj")}});
  REQUIRE_THROWS_WITH(OpenCatalog((dir / "nomodel.sh3f").string()),
                      Catch::Contains("model#1: entry 'box/missing.obj' is not in the archive"));
  std::filesystem::remove_all(dir);
}
