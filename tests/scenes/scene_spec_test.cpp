#include "scenes/scene_spec.h"

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/json_io.h"
#include "scenes/scene_folder.h"
#include "test_util.h"

using namespace mjnav;
using namespace mjnav::scenes;

namespace {

SceneSpec Sample() {
  SceneSpec s;
  s.name = "sample";
  s.seed = 3;
  s.rooms.push_back({0, "kitchen", {0, 0, 4, 3}, {0.5f, 0.4f, 0.3f, 1}, {0.9f, 0.9f, 0.8f, 1}});
  Wall w;
  w.a = {0, 0};
  w.b = {4, 0};
  w.room = 0;
  s.walls.push_back(w);
  Door d;
  d.center = {2, 0};
  d.rooms[0] = 0;
  d.exterior = true;
  s.doors.push_back(d);
  SceneObject o;
  o.category = "Refrigerator";
  o.catalog_id = "primitive#fridge";
  o.name = "fridge";
  o.room = 0;
  o.position = {1, 1, 0};
  o.yaw_deg = 90;
  o.size = {0.7, 0.6, 1.8};
  s.objects.push_back(o);
  return s;
}

}  // namespace

TEST_CASE("SceneSpec survives a JSON round trip", "[scenes]") {
  SceneSpec s = Sample();
  Json j = s.ToJson();
  SceneSpec back = SceneSpec::FromJson(j, "scene.json");
  CHECK(back.ToJson() == j);
  Rect f = back.objects[0].Footprint();  // yaw 90 swaps width and depth
  CHECK(f.width() == Approx(0.6));
  CHECK(f.depth() == Approx(0.7));
}

TEST_CASE("a scene.json with a bad field names the file and the field", "[scenes]") {
  Json j = Sample().ToJson();
  auto expect = [](Json doc, const std::string& message) {
    REQUIRE_THROWS_WITH(SceneSpec::FromJson(doc, "scene.json"), message);
  };
  Json bad = j;
  bad["objects"][0]["size"][1] = -1;
  expect(bad, "scene.json: objects[0].size[1]: must be in [0.001, 100], got -1");
  bad = j;
  bad["objects"][0]["category"] = "Spaceship";
  expect(bad, "scene.json: objects[0].category: unknown category 'Spaceship'");
  bad = j;
  bad["rooms"][0]["rect"] = {4, 0, 0, 3};
  expect(bad, "scene.json: rooms[0].rect: must have x1 > x0 and y1 > y0");
  bad = j;
  bad["doors"][0]["rooms"] = {0, 5};
  expect(bad, "scene.json: doors[0].rooms[1]: room 5 does not exist");
  bad = j;
  bad["grid"]["views"] = 5;
  expect(bad, "scene.json: grid: views: 5 is not one of 4, 6, 8, 12");
  bad = j;
  bad["walls"][0]["colour"] = 1;
  expect(bad, "scene.json: walls[0].colour: unknown field");
  bad = j;
  bad.erase("rooms");
  expect(bad, "scene.json: rooms: missing");
  bad = j;
  bad["objects"][0]["yaw_deg"] = 45;
  expect(bad, "scene.json: objects[0].yaw_deg: must be a multiple of 90");
}

TEST_CASE("loading a scene folder reports missing or corrupt files", "[scenes]") {
  auto dir = testing::FreshDir("load_folder");
  REQUIRE_THROWS_WITH(LoadSceneFolder(dir / "absent"), Catch::Contains("not a scene folder"));
  WriteJsonFile(dir / kSceneJson, Sample().ToJson());
  REQUIRE_THROWS_WITH(LoadSceneFolder(dir), Catch::Contains("navgraph.json: cannot open"));
  WriteFileAtomic(dir / kNavGraphJson, "{\"nodes\": [");
  REQUIRE_THROWS_WITH(LoadSceneFolder(dir), Catch::Contains("navgraph.json: not valid JSON"));
  std::filesystem::remove_all(dir);
}
