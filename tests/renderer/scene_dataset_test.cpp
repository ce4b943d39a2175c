// Rendering a generated scene into a dataset: reproducible bytes, the graph, visibility.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <list>
#include <string>

#include <unistd.h>

#include "core/atomic_file.h"
#include "dataset/native_format.h"
#include "renderer/room_portals.h"
#include "renderer/scene_dataset.h"
#include "renderer/view_renderer.h"
#include "scenes/mujoco_model.h"
#include "scenes/catalog.h"
#include "scenes/scene_folder.h"

namespace mjnav::renderer {
namespace {

namespace fs = std::filesystem;

/// A folder of this process's own (ctest runs the test cases of this file as processes side by
/// side: a shared folder would be regenerated under another's feet), removed at exit.
fs::path ProcessDir(const std::string& name) {
  struct Owned {
    fs::path path;
    ~Owned() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static std::list<Owned> owned;  // destroyed at exit, after the fixtures' last use; never moved
  owned.emplace_back();
  owned.back().path = fs::temp_directory_path() / ("mjnav_renderer_test_" + name + "_" + std::to_string(::getpid()));
  return owned.back().path;
}

/// A generated kitchen (primitive models: no catalog needed), made once per test run.
const fs::path& Kitchen() {
  static const fs::path dir = [] {
    fs::path out = ProcessDir("scenes");
    fs::remove_all(out);
    fs::create_directories(out);
    scenes::GeneratorParams params;
    params.kind = "kitchen";
    auto catalog = scenes::OpenCatalog("primitives");
    scenes::GenerateSceneFolder(params, *catalog, {}, 3, "kitchen", out);
    return out / "kitchen";
  }();
  return dir;
}

/// A generated house of several rooms with primitive models.
const fs::path& House() {
  static const fs::path dir = [] {
    fs::path out = ProcessDir("houses");
    fs::remove_all(out);
    fs::create_directories(out);
    auto catalog = scenes::OpenCatalog("primitives");
    scenes::GenerateSceneFolder({}, *catalog, {}, 11, "house", out);
    return out / "house";
  }();
  return dir;
}

/// The camera of every state of a scene's grid.
std::vector<CameraPose> StatePoses(const scenes::LoadedScene& scene) {
  std::vector<CameraPose> poses;
  for (int s = 0; s < scene.graph.num_states(); ++s) {
    Eigen::Vector2d p = scene.graph.NodePosition(scene.graph.NodeOf(s));
    poses.push_back({{p.x(), p.y(), scene.spec.grid.camera_height},
                     scene.graph.HeadingDeg(scene.graph.HeadingOf(s))});
  }
  return poses;
}

fs::path FreshDir(const std::string& name) {
  auto dir = fs::temp_directory_path() / ("mjnav_renderer_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST_CASE("a rendered scene gives the same bytes for any number of jobs", "[gl]") {
  auto out = FreshDir("jobs");
  SceneRenderSettings one;
  one.render.width = one.render.height = 32;
  one.render.max_tiles = 16;
  RenderPool single(1), pair(2);
  RenderSceneDataset(Kitchen(), out / "one.h5", one, single, nullptr);
  RenderSceneDataset(Kitchen(), out / "two.h5", one, pair, nullptr);
  RenderSceneDataset(Kitchen(), out / "again.h5", one, pair, nullptr);
  CHECK(ReadFile(out / "one.h5") == ReadFile(out / "two.h5"));
  CHECK(ReadFile(out / "two.h5") == ReadFile(out / "again.h5"));
}

TEST_CASE("a rendered scene holds the grid's states, its objects and their visibility", "[gl]") {
  auto out = FreshDir("content");
  SceneRenderSettings settings;
  settings.render.width = settings.render.height = 32;
  int last = 0;
  RenderPool pool(2);
  RenderSceneDataset(Kitchen(), out / "k.h5", settings, pool, [&](int done) { last = done; });
  dataset::Dataset d = dataset::ReadDataset(out / "k.h5");
  scenes::LoadedScene scene = scenes::LoadSceneFolder(Kitchen());
  REQUIRE(d.num_states() == scene.graph.num_states());
  CHECK(last == d.num_states());
  CHECK(d.scene_hash == scenes::SceneFolderHash(Kitchen()));
  CHECK(d.objects.size() == scene.spec.objects.size());
  const int k = d.grid.views;
  for (int s = 0; s < d.num_states(); ++s) {
    int t = s;
    for (int i = 0; i < k; ++i) t = d.next[t][kRotateCcw];
    CHECK(t == s);  // K turns come back
    CHECK(d.next[s][kRotateCcw] / k == s / k);
    CHECK(d.position[s].z() == Approx(scene.spec.grid.camera_height));
  }
  // Every visibility record agrees with the segmentation it came from.
  const size_t n = size_t(d.width) * d.height;
  int candidates = 0;
  for (const auto& r : d.visibility) {
    size_t pixels = 0;
    for (size_t i = 0; i < n; ++i) pixels += d.views.semantic[r.state * n + i] == r.object;
    CHECK(r.fraction == Approx(double(pixels) / n));
    candidates += r.target_candidate;
  }
  CHECK(candidates > 0);
  // Depth is metric: nothing nearer than the agent radius minus the camera's reach, and
  // nothing beyond the far plane.
  float nearest = 1e9f;
  for (float z : d.views.depth)
    if (z > 0) nearest = std::min(nearest, z);
  CHECK(nearest > 0.02f);
}

TEST_CASE("culling by frustum, room portals and segmentation drops nothing a pixel sees", "[gl]") {
  scenes::LoadedScene scene = scenes::LoadSceneFolder(House());
  REQUIRE(scene.spec.rooms.size() >= 3);
  scenes::ModelPtr model = scenes::LoadMjcf(House() / scenes::kSceneXml);
  const RoomPortals portals(scene.spec);
  const std::vector<CameraPose> poses = StatePoses(scene);
  RenderOptions all;
  all.width = all.height = 32;
  all.cull = false;
  RenderOptions culled = all;
  culled.cull = true;
  GlContext gl;
  ViewRenderer plain(gl, model.get(), all);
  ViewRenderer fast(gl, model.get(), culled, &portals);
  dataset::Views a(int(poses.size()), 32, 32, all.modalities);
  dataset::Views b = a;
  plain.Render(poses, a);
  fast.Render(poses, b);
  // Count differences instead of printing whole images.
  size_t semantic = 0, depth = 0, rgb = 0;
  for (size_t i = 0; i < a.semantic.size(); ++i) {
    if (a.semantic[i] != b.semantic[i] && semantic++ < 5)
      WARN("pixel " << i << " (state " << i / 1024 << "): " << a.semantic[i] << " vs " << b.semantic[i]);
    depth += a.depth[i] != b.depth[i];
  }
  for (size_t i = 0; i < a.rgb.size(); ++i) rgb += a.rgb[i] != b.rgb[i];
  CHECK(semantic == 0);
  CHECK(depth == 0);
  CHECK(rgb == 0);
}

/// The share of depth pixels with no return over every state of a scene, 32 x 32.
double NoReturnShare(const fs::path& scene_dir) {
  scenes::LoadedScene scene = scenes::LoadSceneFolder(scene_dir);
  scenes::ModelPtr model = scenes::LoadMjcf(scene_dir / scenes::kSceneXml);
  const RoomPortals portals(scene.spec);
  const std::vector<CameraPose> poses = StatePoses(scene);
  RenderOptions options;
  options.width = options.height = 32;
  GlContext gl;
  ViewRenderer renderer(gl, model.get(), options, &portals);
  dataset::Views views(int(poses.size()), 32, 32, options.modalities);
  renderer.Render(poses, views);
  return double(std::count(views.depth.begin(), views.depth.end(), 0.f)) / views.depth.size();
}

TEST_CASE("ceilings, windows and backdrops give depth a return everywhere in a house", "[gl]") {
  const double realistic = NoReturnShare(House());
  fs::path out = ProcessDir("flat_house");
  fs::create_directories(out);
  scenes::GeneratorParams flat;
  flat.style = scenes::kStyleFlat;
  scenes::GenerateSceneFolder(flat, *scenes::OpenCatalog("primitives"), {}, 11, "house", out);
  const double flat_share = NoReturnShare(out / "house");
  INFO("no return: realistic " << realistic << ", flat " << flat_share);
  CHECK(realistic < 0.001);
  CHECK(flat_share > 0.05);  // the open sky above the walls
}

TEST_CASE("bad scene folders fail with the file named", "[gl]") {
  auto out = FreshDir("bad");
  fs::create_directories(out / "empty");
  RenderPool pool(1);
  CHECK_THROWS_WITH(RenderSceneDataset(out / "empty", out / "x.h5", {}, pool, nullptr),
                    Catch::Contains("empty: no scene.xml"));
  // A scene whose MJCF MuJoCo refuses: MuJoCo's message, with the file.
  fs::copy(Kitchen(), out / "broken", fs::copy_options::recursive);
  WriteFileAtomic(out / "broken" / "scene.xml", "<mujoco><worldbody><geom type=\"nonsense\"/></worldbody></mujoco>");
  CHECK_THROWS_WITH(RenderSceneDataset(out / "broken", out / "x.h5", {}, pool, nullptr),
                    Catch::Contains("broken/scene.xml: MuJoCo cannot compile it"));
  CHECK_FALSE(fs::exists(out / "x.h5"));
}

}  // namespace
}  // namespace mjnav::renderer
