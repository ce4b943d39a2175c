#include "scenes/mesh_scene_import.h"

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "scenes/mujoco_model.h"
#include "scenes/ray_probe.h"
#include "scenes/scene_folder.h"
#include "test_util.h"

using namespace mjnav;
using namespace mjnav::scenes;

namespace {

// An open 5 x 4 m room, y-up, floor at y = 1 (single-sided quads, no ceiling, so not
// watertight), and a 1 m crate standing in it.
std::string OpenRoomObj() {
  return "o room\n"
         "v 0 1 0\nv 5 1 0\nv 5 1 -4\nv 0 1 -4\n"          // floor corners 1-4
         "v 0 3.5 0\nv 5 3.5 0\nv 5 3.5 -4\nv 0 3.5 -4\n"  // wall tops 5-8
         "f 1 2 3\nf 1 3 4\n"
         "f 1 5 6\nf 1 6 2\nf 2 6 7\nf 2 7 3\nf 3 7 8\nf 3 8 4\nf 4 8 5\nf 4 5 1\n"
         "o crate\n"
         "v 2 1 -1\nv 3 1 -1\nv 3 1 -2\nv 2 1 -2\nv 2 2 -1\nv 3 2 -1\nv 3 2 -2\nv 2 2 -2\n"
         "f 9 10 14\nf 9 14 13\nf 10 11 15\nf 10 15 14\nf 11 12 16\nf 11 16 15\n"
         "f 12 9 13\nf 12 13 16\nf 13 14 15\nf 13 15 16\n";
}

}  // namespace

TEST_CASE("an open room mesh becomes a scene with its floor found", "[scenes]") {
  testing::ThrowingMujocoErrors errors;
  auto dir = testing::FreshDir("import_room");
  WriteFileAtomic(dir / "room.obj", OpenRoomObj());
  MeshImportParams params;
  params.up = "y";
  NavGraph graph = ImportMeshScene(dir / "room.obj", params, dir / "scene");
  LoadedScene scene = LoadSceneFolder(dir / "scene");
  CHECK(scene.spec.kind == "imported");
  CHECK(scene.spec.import.floor_z == Approx(1.0));
  CHECK(graph.num_nodes() == scene.graph.num_nodes());
  // Interior x in {0.5..4.5}, y in {0.5..3.5}: 9 x 7 = 63, minus points within 0.2 m of
  // the crate [2, 3] x [1, 2] (a 3 x 3 block of lattice points on or in it).
  CHECK(graph.num_nodes() == 63 - 9);
  ModelPtr m = LoadMjcf(dir / "scene" / kSceneXml);
  DataPtr d = MakeData(m.get());
  for (int n = 0; n < graph.num_nodes(); ++n)
    CHECK(RayFanClearance(m.get(), d.get(), graph.NodePosition(n), params.grid) >= 0.2 - 1e-6);
  CHECK(std::filesystem::exists(dir / "scene" / kMapPng));
  std::filesystem::remove_all(dir);
}

TEST_CASE("importing bad input fails clearly and writes nothing", "[scenes]") {
  auto dir = testing::FreshDir("import_bad");
  WriteFileAtomic(dir / "lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n");
  MeshImportParams params;
  REQUIRE_THROWS_WITH(ImportMeshScene(dir / "lines.obj", params, dir / "scene"),
                      Catch::Contains("has no triangles"));
  CHECK_FALSE(std::filesystem::exists(dir / "scene"));
  params.scale = -1;
  REQUIRE_THROWS_WITH(ImportMeshScene(dir / "lines.obj", params, dir / "scene"),
                      Catch::Contains("--scale -1: must be positive"));
  std::filesystem::remove_all(dir);
}
