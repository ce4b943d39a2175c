// Generated houses checked on what MuJoCo compiled, not on the generator's bookkeeping.

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "core/atomic_file.h"
#include "core/rng.h"
#include "scenes/catalog.h"
#include "scenes/geom_names.h"
#include "scenes/mujoco_model.h"
#include "scenes/ray_probe.h"
#include "scenes/scene_folder.h"
#include "test_util.h"

namespace fs = std::filesystem;
using namespace mjnav;
using namespace mjnav::scenes;

namespace {

struct Box3 {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = Eigen::Vector3d::Constant(-1e30);
  void Grow(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool Overlaps(const Box3& o, double shrink) const {
    for (int k = 0; k < 3; ++k)
      if (lo[k] + shrink >= o.hi[k] - shrink || o.lo[k] + shrink >= hi[k] - shrink) return false;
    return true;
  }
};

// World bounds of one compiled geom from its real vertices (meshes) or corners (boxes).
Box3 GeomBounds(const mjModel* m, const mjData* d, int g) {
  Box3 b;
  Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rot(d->geom_xmat + 9 * g);
  Eigen::Map<const Eigen::Matrix<mjtNum, 3, 1>> pos(d->geom_xpos + 3 * g);
  if (m->geom_type[g] == mjGEOM_MESH) {
    int mesh = m->geom_dataid[g];
    for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
      const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
      b.Grow(rot * Eigen::Vector3d(p[0], p[1], p[2]) + pos);
    }
  } else {
    const mjtNum* s = m->geom_size + 3 * g;
    for (int k = 0; k < 8; ++k)
      b.Grow(rot * Eigen::Vector3d(k & 1 ? s[0] : -s[0], k & 2 ? s[1] : -s[1], k & 4 ? s[2] : -s[2]) + pos);
  }
  return b;
}

GeneratedScene Generate(const std::string& catalog_name, uint64_t seed, const fs::path& out,
                        const std::string& name = "house") {
  auto catalog = OpenCatalog(catalog_name);
  GeneratorParams params;
  ModelOptions models;
  models.cache_dir = out / "cache";
  return GenerateSceneFolder(params, *catalog, models, seed, name, out);
}

void CheckInvariants(const fs::path& dir) {
  testing::ThrowingMujocoErrors mujoco_errors;
  LoadedScene scene = LoadSceneFolder(dir);
  ModelPtr model = LoadMjcf(dir / kSceneXml);  // MuJoCo's own compiler accepts it
  DataPtr data = MakeData(model.get());
  const mjModel* m = model.get();
  const SceneSpec& spec = scene.spec;

  // Every room is reached by the (single, connected) navigation graph, so doors connect them.
  for (const Room& r : spec.rooms) {
    int inside = 0;
    for (int n = 0; n < scene.graph.num_nodes(); ++n) {
      Eigen::Vector2d p = scene.graph.NodePosition(n);
      inside += r.rect.Contains(p.x(), p.y());
    }
    INFO("room " << r.id << " " << r.type);
    CHECK(inside > 0);
  }
  int exterior = 0;
  for (const Door& d : spec.doors) exterior += d.exterior;
  CHECK(exterior == 1);

  std::map<int, Box3> objects;
  std::vector<Box3> walls;
  for (int g = 0; g < m->ngeom; ++g) {
    std::string name = mj_id2name(m, mjOBJ_GEOM, g);
    Box3 b = GeomBounds(m, data.get(), g);
    int obj = ObjectIdOfGeom(name);
    if (obj >= 0) {
      Box3& o = objects[obj];
      o.Grow(b.lo);
      o.Grow(b.hi);
    } else if (name.rfind("wall", 0) == 0) {
      walls.push_back(b);
    }
  }
  REQUIRE(objects.size() == spec.objects.size());
  for (const auto& [id, box] : objects) {
    const SceneObject& o = spec.objects[id];
    Rect room = spec.rooms[o.room].rect;
    double slack = o.category == "Exit" ? 0.1 : 1e-3;  // the exit door sits in the wall
    INFO("object " << id << " " << o.category << " in room " << o.room);
    CHECK(box.lo.x() >= room.x0 - slack);
    CHECK(box.lo.y() >= room.y0 - slack);
    CHECK(box.hi.x() <= room.x1 + slack);
    CHECK(box.hi.y() <= room.y1 + slack);
    for (const auto& [other, other_box] : objects)
      if (other > id) {
        INFO("against object " << other << " " << spec.objects[other].category);
        CHECK_FALSE(box.Overlaps(other_box, 1e-4));
      }
    for (const Box3& w : walls) CHECK_FALSE(box.Overlaps(w, 1e-4));
  }

  // No navigable node within the agent radius of any geometry (independent ray fans).
  RayFan fan;
  fan.directions = 24;
  for (int n = 0; n < scene.graph.num_nodes(); ++n) {
    double clearance = RayFanClearance(m, data.get(), scene.graph.NodePosition(n), spec.grid, fan);
    INFO("node " << n);
    CHECK(clearance >= spec.grid.agent_radius - 1e-4);
  }
  // K rotations return; forward then back returns where not blocked.
  const NavGraph& g = scene.graph;
  for (int s = 0; s < g.num_states(); ++s) {
    int r = s;
    for (int k = 0; k < g.views(); ++k) r = g.Step(r, kRotateCcw);
    CHECK(r == s);
    int f = g.Next(s, kMoveForward);
    if (f >= 0) CHECK(g.Next(f, kMoveBack) == s);
  }
}

}  // namespace

TEST_CASE("a default Sweet Home 3D house is valid on its compiled geometry", "[scenes]") {
  auto out = testing::FreshDir("house_sh3d");
  GeneratedScene scene = Generate("sweethome3d", 11, out);
  CheckInvariants(out / "house");
  std::set<std::string> categories;
  for (const SceneObject& o : scene.spec.objects) {
    categories.insert(o.category);
    CHECK_FALSE(o.license.empty());
  }
  for (const char* c : {"Table", "Exit", "Couch", "Refrigerator", "Sink", "TV", "Microwave"})
    CHECK(categories.count(c) == 1);
  CHECK(scene.graph.num_nodes() >= 150);
  CHECK(scene.spec.rooms.size() >= 3);
  CHECK(scene.spec.rooms.size() <= 8);
  CHECK(fs::exists(out / "house" / kMapPng));
  fs::remove_all(out);
}

TEST_CASE("houses of several seeds and single rooms hold the invariants", "[scenes]") {
  auto out = testing::FreshDir("house_primitives");
  for (uint64_t seed : {1, 2, 3}) {
    Generate("primitives", seed, out, "h" + std::to_string(seed));
    CheckInvariants(out / ("h" + std::to_string(seed)));
  }
  auto catalog = OpenCatalog("primitives");
  for (const char* kind : {"kitchen", "living_room", "bedroom", "bathroom"}) {
    GeneratorParams params;
    params.kind = kind;
    GenerateSceneFolder(params, *catalog, {}, 5, kind, out);
    CheckInvariants(out / kind);
    CHECK(ReadSceneSpec(out / kind / kSceneJson).rooms.size() == 1);
  }
  fs::remove_all(out);
}

TEST_CASE("the same seed gives byte-identical scene files", "[scenes]") {
  auto a = testing::FreshDir("determinism_a"), b = testing::FreshDir("determinism_b");
  Generate("sweethome3d", 7, a);
  Generate("sweethome3d", 7, b);
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(a / "house"))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), a / "house").string());
  std::sort(files.begin(), files.end());
  CHECK(files.size() > 10);
  for (const std::string& f : files) {
    INFO(f);
    REQUIRE(fs::exists(b / "house" / f));
    CHECK(ReadFile(a / "house" / f) == ReadFile(b / "house" / f));
  }
  Generate("sweethome3d", 8, b, "other");
  CHECK(ReadFile(a / "house" / kSceneJson) != ReadFile(b / "other" / kSceneJson));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST_CASE("generator parameters are validated with the field named", "[scenes]") {
  GeneratorParams p;
  p.min_rooms = 2;
  REQUIRE_THROWS_WITH(p.Validate(), Catch::Contains("rooms: 2:8 must satisfy 3 <= MIN <= MAX <= 8"));
  p = GeneratorParams();
  p.kind = "garage";
  REQUIRE_THROWS_WITH(p.Validate(), Catch::Contains("kind: 'garage'"));
  p = GeneratorParams();
  p.grid.cell = 0.6;
  REQUIRE_THROWS_WITH(p.Validate(), Catch::Contains("cell: 0.6 is outside [0.25, 0.5]"));
}

TEST_CASE("a catalog whose TVs are wider than every counter says so, naming both", "[scenes]") {
  auto dir = testing::FreshDir("tv_too_wide");
  WriteFileAtomic(dir / "box.obj",
                  "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                  "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
                  "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  auto model = [](const std::string& id, const std::string& category, const std::string& size) {
    return R"({"id": ")" + id + R"(", "file": "box.obj", "category": ")" + category + R"(", "size": )" + size +
           R"(, "up": "z"})";
  };
  WriteFileAtomic(dir / "manifest.json",
                  "{\"models\": [" + model("door", "Exit", "[0.9, 0.05, 2.0]") + ", " +
                      model("sofa", "Couch", "[1.8, 0.8, 0.8]") + ", " + model("table", "Table", "[1.0, 0.8, 0.75]") +
                      ", " + model("wall_tv", "TV", "[2.4, 0.3, 0.9]") + ", " +
                      model("sideboard", "Cabinet", "[1.2, 0.5, 0.8]") + "]}");
  auto catalog = OpenCatalog(dir.string());
  GeneratorParams params;
  params.kind = "living_room";
  REQUIRE_THROWS_WITH(GenerateSceneFolder(params, *catalog, {}, 1, "room", dir / "out"),
                      Catch::Contains("no TV model fits on a Cabinet counter (0.4-1.1 m high): the smallest TV, "
                                      "'wall_tv', is 2.40 x 0.30 m, the widest counter, 'sideboard', is 1.20 x 0.50 m"));
  std::filesystem::remove_all(dir);
}
