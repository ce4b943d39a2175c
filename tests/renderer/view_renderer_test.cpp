// The renderer against a room of known geometry: metric depth, orientation, segmentation.

#include <catch2/catch.hpp>

#include <cmath>

#include "core/atomic_file.h"
#include "core/canvas.h"
#include "dataset/visibility.h"
#include "renderer/view_renderer.h"
#include "scenes/mesh.h"
#include "tests/renderer/box_room.h"

namespace mjnav::renderer {
namespace {

using dataset::Views;

struct Rendered {
  Views views;
  double near = 0, far = 0;
};

Rendered RenderBoxRoom(const std::vector<CameraPose>& poses, RenderOptions options = {}) {
  auto model = testing::LoadBoxRoom();
  GlContext gl;
  ViewRenderer renderer(gl, model.get(), options);
  Rendered r{Views(int(poses.size()), options.width, options.height, options.modalities),
             renderer.near_plane(), renderer.far_plane()};
  renderer.Render(poses, r.views);
  return r;
}

const Eigen::Vector3d kCentre(0, 0, 1.2);

// Vertical image-plane coordinate of the centre of row y (y = 0 the top row).
double RowSlope(int y, int height, double tan_half_y) {
  return (1.0 - 2.0 * (y + 0.5) / height) * tan_half_y;
}

TEST_CASE("planar depth equals the analytic distance within 1 cm", "[gl]") {
  Rendered r = RenderBoxRoom({{kCentre, 0}});
  const Views& v = r.views;
  REQUIRE(r.near == Approx(0.02));
  REQUIRE(r.far == Approx(50));
  auto depth = [&](int x, int y) { return v.depth[size_t(y) * v.width + x]; };
  // The red box's front face, straight ahead.
  CHECK(depth(32, 32) == Approx(1.8).margin(0.01));
  // The +x wall beside it: planar depth is 2 m wherever the wall is seen.
  for (int x : {3, 10, 52, 60}) CHECK(depth(x, 20) == Approx(2.0).margin(0.01));
  // The floor below: 1.2 m down along the pixel's ray.
  for (int y : {56, 60, 63}) {
    double slope = -RowSlope(y, v.height, 1.0);
    CHECK(depth(20, y) == Approx(1.2 / slope).margin(0.01));
  }
  // No ceiling: the top rows see nothing, marked as no return.
  for (int x = 0; x < v.width; ++x) CHECK(depth(x, 0) == 0.0f);
}

TEST_CASE("the floor is at the bottom and heading 0 looks along +x", "[gl]") {
  Rendered r = RenderBoxRoom({{kCentre, 0}, {kCentre, 90}, {kCentre, 180}, {kCentre, 360}});
  const Views& v = r.views;
  const size_t n = size_t(v.width) * v.height;
  auto label = [&](int view, int x, int y) { return v.semantic[view * n + size_t(y) * v.width + x]; };
  CHECK(label(0, 32, 32) == 1);   // +x: the red box
  CHECK(label(1, 32, 32) == 2);   // +y (90 deg counter-clockwise): the blue box
  CHECK(label(2, 32, 32) == dataset::kLabelStructure);  // -x: a bare wall
  CHECK(label(0, 32, 63) == dataset::kLabelStructure);  // floor at the bottom
  CHECK(label(0, 32, 0) == dataset::kLabelNothing);     // open sky at the top
  // The red box's pixels are red in the colour image.
  const uint8_t* centre = &v.rgb[3 * (size_t(32) * v.width + 32)];
  CHECK(int(centre[0]) > 2 * int(centre[1]));
  CHECK(int(centre[0]) > 2 * int(centre[2]));
  // A full turn gives the same image, byte for byte.
  CHECK(std::equal(v.rgb.begin(), v.rgb.begin() + 3 * n, v.rgb.begin() + 9 * n));
  CHECK(std::equal(v.depth.begin(), v.depth.begin() + n, v.depth.begin() + 3 * n));
}

TEST_CASE("segmentation gives the object's id and visibility fractions add up", "[gl]") {
  Rendered r = RenderBoxRoom({{kCentre, 0}, {kCentre, 45}});
  const Views& v = r.views;
  auto records = dataset::ComputeVisibility(v, 0, {});
  const size_t n = size_t(v.width) * v.height;
  for (int view = 0; view < 2; ++view) {
    double sum = 0;
    for (const auto& rec : records)
      if (rec.state == view) sum += rec.fraction;
    for (size_t i = 0; i < n; ++i)
      if (v.semantic[view * n + i] < 0) sum += 1.0 / n;
    CHECK(sum == Approx(1.0).margin(1e-6));
  }
  // The red box seen straight on: 0.6 m square at 1.8 m spans 2 * atan(0.3 / 1.8) of the
  // 90 degree view, i.e. 0.6 / 1.8 / 2 of the image width.
  const dataset::VisibilityRecord* red = nullptr;
  for (const auto& rec : records)
    if (rec.state == 0 && rec.object == 1) red = &rec;
  REQUIRE(red != nullptr);
  double side = 0.6 / 1.8 / 2.0 * 64;
  CHECK(red->box[2] - red->box[0] + 1 == Approx(side).margin(1.5));
  CHECK(red->box[3] - red->box[1] + 1 == Approx(side).margin(1.5));
  CHECK(red->fraction == Approx(side * side / n).margin(0.01));
  CHECK(red->mean_depth == Approx(1.8).margin(0.01));
  CHECK(red->target_candidate);
}

TEST_CASE("culling is exact, repeated renders give identical bytes, tiles agree", "[gl]") {
  std::vector<CameraPose> poses;
  for (int k = 0; k < 12; ++k) poses.push_back({Eigen::Vector3d(-1 + 0.15 * k, 0.3, 1.2), 30.0 * k});
  RenderOptions single;
  single.max_tiles = 1;
  single.cull = false;
  RenderOptions culled = single;
  culled.cull = true;
  RenderOptions tiled;
  tiled.max_tiles = 5;
  Rendered a = RenderBoxRoom(poses, single);
  Rendered b = RenderBoxRoom(poses, culled);
  Rendered c = RenderBoxRoom(poses, tiled);
  Rendered d = RenderBoxRoom(poses, tiled);
  // Culling drops only geoms no pixel sees.
  CHECK(a.views.rgb == b.views.rgb);
  CHECK(a.views.depth == b.views.depth);
  CHECK(a.views.semantic == b.views.semantic);
  // The same options give the same bytes.
  CHECK(c.views.rgb == d.views.rgb);
  CHECK(c.views.depth == d.views.depth);
  CHECK(c.views.semantic == d.views.semantic);
  // A view's place in the tiled framebuffer moves a few edge pixels at most (rasterisation
  // rounding); chunking never depends on --jobs, so files stay reproducible.
  size_t differ = 0;
  for (size_t i = 0; i < a.views.semantic.size(); ++i) differ += a.views.semantic[i] != c.views.semantic[i];
  CHECK(differ < a.views.semantic.size() / 500);
}

TEST_CASE("non-square images keep the horizontal field of view", "[gl]") {
  RenderOptions options;
  options.width = 48;
  options.height = 32;
  Rendered r = RenderBoxRoom({{kCentre, 0}}, options);
  const Views& v = r.views;
  CHECK(v.depth[size_t(16) * 48 + 24] == Approx(1.8).margin(0.01));
  // Floor at the bottom row, with the vertical half-angle tan = 32 / 48.
  double slope = -RowSlope(31, 32, 32.0 / 48.0);
  CHECK(v.depth[size_t(31) * 48 + 10] == Approx(1.2 / slope).margin(0.01));
}

TEST_CASE("render options out of range are refused naming the field", "[gl]") {
  RenderOptions o;
  o.width = 15;
  CHECK_THROWS_WITH(o.Validate(), Catch::Contains("width: 15"));
  o.width = 64;
  o.height = 513;
  CHECK_THROWS_WITH(o.Validate(), Catch::Contains("height: 513"));
  CHECK_THROWS_WITH(dataset::Modalities::Parse("rgb,normals", "--modalities"),
                    Catch::Contains("--modalities: unknown modality 'normals'"));
}

// Standard deviation of the red channel over the middle half of view 0.
double CentreSpread(const Views& v) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int y = v.height / 4; y < 3 * v.height / 4; ++y)
    for (int x = v.width / 4; x < 3 * v.width / 4; ++x) {
      const double r = v.rgb[3 * (size_t(y) * v.width + x)];
      sum += r;
      sum2 += r * r;
      ++n;
    }
  return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
}

// A 2 x 2 m wall mesh 1 m in front of the camera, with or without a checker texture on it.
Views RenderTexturedWall(bool textured) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("mjnav_texture_test_" + std::to_string(textured));
  fs::create_directories(dir);
  Canvas checker(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      checker.SetPixel(x, y, ((x / 8 + y / 8) % 2) ? Rgb{240, 240, 240} : Rgb{30, 30, 30});
  checker.WritePng(dir / "checker.png");
  scenes::MeshPart wall;
  wall.vertices = {{1, -1, 0}, {1, 1, 0}, {1, 1, 2}, {1, -1, 2}, {1.1f, -1, 0}, {1.1f, 1, 0}, {1.1f, 1, 2}, {1.1f, -1, 2}};
  wall.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {1, 0}, {1, 1}, {0, 1}};
  wall.indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
  WriteFileAtomic(dir / "wall.obj", scenes::PartToObj(wall));
  const std::string material = textured ? "texture=\"checker\" " : "";
  WriteFileAtomic(dir / "scene.xml", R"(<mujoco>
  <compiler meshdir="." texturedir="." convexhull="false"/>
  <visual><map znear="0.01" zfar="10"/></visual>
  <asset>
    <texture name="checker" type="2d" file="checker.png"/>
    <material name="m" )" + material + R"(rgba="1 1 1 1"/>
    <mesh name="wall" file="wall.obj"/>
  </asset>
  <worldbody>
    <light directional="true" dir="1 0 0"/>
    <geom name="wall0" type="mesh" mesh="wall" material="m"/>
  </worldbody>
</mujoco>
)");
  auto model = scenes::LoadMjcf(dir / "scene.xml");
  RenderOptions options;
  options.width = options.height = 32;
  GlContext gl;
  ViewRenderer renderer(gl, model.get(), options);
  Views views(1, 32, 32, options.modalities);
  renderer.Render({{{0, 0, 1}, 0}}, views);
  fs::remove_all(dir);
  return views;
}

}  // namespace

TEST_CASE("a textured face's pixels vary where its flat colour's do not", "[gl]") {
  const double textured = CentreSpread(RenderTexturedWall(true));
  const double flat = CentreSpread(RenderTexturedWall(false));
  INFO("spread of the red channel: textured " << textured << ", flat " << flat);
  CHECK(textured > 40);
  CHECK(flat < 2);
}

}  // namespace mjnav::renderer
