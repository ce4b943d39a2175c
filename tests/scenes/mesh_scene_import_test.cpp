#include "scenes/mesh_scene_import.h"

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "scenes/floor_detection.h"
#include "scenes/geom_names.h"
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

/// An axis-aligned box as OBJ shape `name` (z up), vertices numbered from `base` + 1.
std::string BoxObj(const std::string& name, double x0, double y0, double z0, double x1, double y1, double z1, int& base) {
  std::string s = "o " + name + "\n";
  for (int i = 0; i < 8; ++i)
    s += "v " + std::to_string(i & 1 ? x1 : x0) + " " + std::to_string(i & 2 ? y1 : y0) + " " +
         std::to_string(i & 4 ? z1 : z0) + "\n";
  const int f[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                        {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  for (const auto& t : f)
    s += "f " + std::to_string(base + t[0] + 1) + " " + std::to_string(base + t[1] + 1) + " " +
         std::to_string(base + t[2] + 1) + "\n";
  base += 8;
  return s;
}

/// A 4 x 3 m room, z up, as a CAD export draws it: a 10 cm floor slab (top at z = 0.1), four
/// 2.6 m walls of 10 cm, and a ceiling slab; with `storeys` 2 a second one on top.
std::string SlabRoomObj(int storeys, const std::string& extra = "", double z0 = 0) {
  std::string s;
  int base = 0;
  for (int k = 0; k < storeys; ++k) {
    const double z = z0 + 2.8 * k;
    const std::string id = std::to_string(k);
    s += BoxObj("slab" + id, -0.1, -0.1, z, 4.1, 3.1, z + 0.1, base);
    s += BoxObj("wall_s" + id, -0.1, -0.1, z + 0.1, 4.1, 0.0, z + 2.7, base);
    s += BoxObj("wall_n" + id, -0.1, 3.0, z + 0.1, 4.1, 3.1, z + 2.7, base);
    s += BoxObj("wall_w" + id, -0.1, 0.0, z + 0.1, 0.0, 3.0, z + 2.7, base);
    s += BoxObj("wall_e" + id, 4.0, 0.0, z + 0.1, 4.1, 3.0, z + 2.7, base);
  }
  s += BoxObj("roof", -0.1, -0.1, z0 + 2.8 * storeys, 4.1, 3.1, z0 + 2.8 * storeys + 0.1, base);
  return s + extra;
}

}  // namespace

TEST_CASE("a floor slab with thickness: the floor is its top, the one with headroom", "[scenes]") {
  testing::ThrowingMujocoErrors errors;
  auto dir = testing::FreshDir("import_slab");
  WriteFileAtomic(dir / "room.obj", SlabRoomObj(1));
  MeshImportParams params;
  params.up = "z";
  MeshImportResult r = ImportMeshScene(dir / "room.obj", params, dir / "scene");
  REQUIRE(r.floors.size() == 1);
  CHECK(r.floor_z == Approx(0.1));
  // 4 x 3 m inside, 0.5 m lattice, 0.2 m radius: x in 0.5..3.5, y in 0.5..2.5.
  CHECK(r.graph.num_nodes() == 7 * 5);
  std::filesystem::remove_all(dir);
}

TEST_CASE("floors below z = 0 are found as those above", "[scenes]") {
  testing::ThrowingMujocoErrors errors;
  auto dir = testing::FreshDir("import_below");
  WriteFileAtomic(dir / "house.obj", SlabRoomObj(2, "", -7.0));
  MeshImportParams params;
  params.up = "z";
  MeshImportResult r = ImportMeshScene(dir / "house.obj", params, dir / "scene");
  REQUIRE(r.floors.size() == 2);
  CHECK(r.floors[0].z == Approx(-6.9));
  CHECK(r.floors[1].z == Approx(-4.1));
  CHECK(r.graph.num_nodes() == 35);
  std::filesystem::remove_all(dir);
}

TEST_CASE("two storeys: both floors found, --storey and --floor-z choose", "[scenes]") {
  testing::ThrowingMujocoErrors errors;
  auto dir = testing::FreshDir("import_storeys");
  WriteFileAtomic(dir / "house.obj", SlabRoomObj(2));
  MeshImportParams params;
  params.up = "z";
  MeshImportResult r = ImportMeshScene(dir / "house.obj", params, dir / "a");
  REQUIRE(r.floors.size() == 2);
  CHECK(r.floors[0].z == Approx(0.1));
  CHECK(r.floors[1].z == Approx(2.9));
  CHECK(r.floors[0].area == Approx(4.2 * 3.2).epsilon(0.02));  // the slab's top, walls standing on it
  params.storey = 1;
  r = ImportMeshScene(dir / "house.obj", params, dir / "b");
  CHECK(r.floor_z == Approx(2.9));
  CHECK(r.graph.num_nodes() == 35);
  CHECK(LoadSceneFolder(dir / "b").spec.import.storey == 1);
  params.storey = 2;
  CHECK_THROWS_WITH(ImportMeshScene(dir / "house.obj", params, dir / "c"),
                    Catch::Contains("--storey 2: 2 floor levels found (0.10 m (13.4 m^2), 2.90 m (13.4 m^2))"));
  params.storey = -1;
  params.floor_z = 2.9;
  r = ImportMeshScene(dir / "house.obj", params, dir / "d");
  CHECK(r.floors.empty());
  CHECK(r.graph.num_nodes() == 35);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a door leaf blocks a room: the report names it, --exclude drops it", "[scenes]") {
  testing::ThrowingMujocoErrors errors;
  auto dir = testing::FreshDir("import_door");
  // A wall across the room at x = 2 with a 1 m doorway at y in [1, 2], closed by a door leaf.
  int base = 8 * 6;  // after SlabRoomObj(1)'s six boxes
  std::string extra = BoxObj("partition_a", 1.95, 0.0, 0.1, 2.05, 1.0, 2.7, base);  // in order: base moves
  extra += BoxObj("partition_b", 1.95, 2.0, 0.1, 2.05, 3.0, 2.7, base);
  extra += BoxObj("door_leaf", 1.98, 1.0, 0.1, 2.02, 2.0, 2.2, base);
  WriteFileAtomic(dir / "room.obj", SlabRoomObj(1, extra));
  MeshImportParams params;
  params.up = "z";
  MeshImportResult closed = ImportMeshScene(dir / "room.obj", params, dir / "closed");
  REQUIRE(!closed.blockers.empty());
  bool named = false;
  for (const auto& [name, count] : closed.blockers) named = named || (name == "door_leaf" && count > 0);
  CHECK(named);
  params.exclude = "door";
  MeshImportResult open = ImportMeshScene(dir / "room.obj", params, dir / "open");
  CHECK(open.excluded_parts == 1);
  CHECK(open.graph.num_nodes() > closed.graph.num_nodes());  // both halves, joined by the doorway
  params.exclude = "(";
  CHECK_THROWS_WITH(ImportMeshScene(dir / "room.obj", params, dir / "bad"), Catch::Contains("--exclude: not a regular expression (RE2 syntax): missing )"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("furniture becomes objects: built-in names and --objects rules", "[scenes]") {
  testing::ThrowingMujocoErrors errors;
  auto dir = testing::FreshDir("import_objects");
  int base = 8 * 6;  // after SlabRoomObj(1)'s six boxes
  std::string extra = BoxObj("Sofa_01", 0.5, 0.5, 0.1, 2.0, 1.3, 0.9, base);  // in order: base moves
  extra += BoxObj("thing_42", 3.0, 2.0, 0.1, 3.6, 2.6, 1.0, base);
  WriteFileAtomic(dir / "room.obj", SlabRoomObj(1, extra));
  WriteFileAtomic(dir / "objects.json", R"([{"match": "^thing", "category": "Refrigerator"}])");
  MeshImportParams params;
  params.up = "z";
  params.objects_file = (dir / "objects.json").string();
  MeshImportResult r = ImportMeshScene(dir / "room.obj", params, dir / "scene");
  CHECK(r.objects == 2);
  CHECK(r.categorised == 2);
  LoadedScene scene = LoadSceneFolder(dir / "scene");
  REQUIRE(scene.spec.objects.size() == 2);
  std::map<std::string, const SceneObject*> by_name;
  for (const auto& o : scene.spec.objects) by_name[o.name] = &o;
  REQUIRE(by_name.count("Sofa_01"));
  CHECK(by_name["Sofa_01"]->category == "Couch");
  CHECK(by_name["Sofa_01"]->position.z() == Approx(0.0).margin(1e-6));  // on the floor
  CHECK(by_name["Sofa_01"]->size.x() == Approx(1.5).margin(1e-5));
  CHECK(by_name["thing_42"]->category == "Refrigerator");
  // Their geoms carry the object ids (segmentation).
  ModelPtr m = LoadMjcf(dir / "scene" / kSceneXml);
  int object_geoms = 0;
  for (int g = 0; g < m->ngeom; ++g) object_geoms += ObjectIdOfGeom(mj_id2name(m.get(), mjOBJ_GEOM, g)) >= 0;
  CHECK(object_geoms >= 2);
  WriteFileAtomic(dir / "bad.json", R"([{"match": "x", "category": "Spaceship"}])");
  params.objects_file = (dir / "bad.json").string();
  CHECK_THROWS_WITH(ImportMeshScene(dir / "room.obj", params, dir / "bad"),
                    Catch::Contains("bad.json: [0].category: 'Spaceship' is not a category"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("units and axes: glTF and IFC are y up, implausible sizes suggest a --scale", "[scenes]") {
  CHECK(ResolveUpAxis("auto", "house.glb") == "y");
  CHECK(ResolveUpAxis("auto", "house.GLTF") == "y");
  CHECK(ResolveUpAxis("auto", "house.ifc") == "y");
  CHECK(ResolveUpAxis("auto", "house.obj") == "z");
  CHECK(ResolveUpAxis("z", "house.glb") == "z");
  CHECK(ScaleWarning(396, 1).find("in millimetres --scale 0.001") != std::string::npos);  // an engine in mm
  CHECK(ScaleWarning(1200, 1).find("centimetres try --scale 0.01") != std::string::npos);  // a house in cm
  CHECK(ScaleWarning(0.4, 1).find("too small") != std::string::npos);
  CHECK(ScaleWarning(12, 1).empty());
}

TEST_CASE("an open room mesh becomes a scene with its floor found", "[scenes]") {
  testing::ThrowingMujocoErrors errors;
  auto dir = testing::FreshDir("import_room");
  WriteFileAtomic(dir / "room.obj", OpenRoomObj());
  MeshImportParams params;
  params.up = "y";
  NavGraph graph = ImportMeshScene(dir / "room.obj", params, dir / "scene").graph;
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
