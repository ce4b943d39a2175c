// Rendering a list of scenes (renderer/render_scenes.h): which folders a run takes, and the
// checks made before anything is rendered.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "renderer/render_scenes.h"
#include "scenes/scene_folder.h"

namespace mjnav::renderer {
namespace {

namespace fs = std::filesystem;

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mjnav_render_scenes_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void FakeScene(const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / scenes::kSceneXml) << "<mujoco/>";
}

TEST_CASE("a folder of scene folders stands for each of them by name, a scene folder for itself") {
  const fs::path root = Fresh("list");
  FakeScene(root / "set/house_0001");
  FakeScene(root / "set/house_0000");
  fs::create_directories(root / "set/notes");  // no scene.xml: not a scene
  FakeScene(root / "single");
  const auto dirs = SceneFoldersIn({(root / "set/").string(), (root / "single").string(), (root / "missing").string()});
  REQUIRE(dirs.size() == 4);
  CHECK(dirs[0] == root / "set/house_0000");
  CHECK(dirs[1] == root / "set/house_0001");
  CHECK(dirs[2] == root / "single");
  CHECK(dirs[3] == root / "missing");  // refused by RenderScenes, naming it
  fs::remove_all(root);
}

TEST_CASE("RenderScenes refuses a missing scene, two scenes of one name and --out inside a scene, writing nothing") {
  const fs::path root = Fresh("refuse");
  RenderScenesOptions o;
  o.out = (root / "data").string();
  o.scenes = {(root / "nowhere").string()};
  CHECK_THROWS_WITH(RenderScenes(o), Catch::Contains("nowhere: not a scene folder"));
  FakeScene(root / "a/house");
  FakeScene(root / "b/house");
  o.scenes = {(root / "a/house").string(), (root / "b/house").string()};
  CHECK_THROWS_WITH(RenderScenes(o), Catch::Contains("two scenes named house would write the same file"));
  o.scenes = {(root / "a/house").string()};
  o.out = (root / "a/house/data").string();
  CHECK_THROWS_WITH(RenderScenes(o), Catch::Contains("is inside the scene folder"));
  CHECK_FALSE(fs::exists(root / "data"));
  CHECK_FALSE(fs::exists(root / "a/house/data"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace mjnav::renderer
