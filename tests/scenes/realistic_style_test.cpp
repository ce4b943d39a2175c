// The realistic style of generated houses, checked on what MuJoCo compiled: ceilings in the
// group simulate hides, a lamp per room, windows onto a backdrop, textures kept; and the flat
// style giving the bytes of houses generated before styles existed.

#include <catch2/catch.hpp>

#include <string>

#include "core/atomic_file.h"
#include "core/png_chunks.h"
#include "core/canvas.h"
#include "core/json_io.h"
#include "scenes/catalog.h"
#include "scenes/mesh_import.h"
#include "scenes/mujoco_model.h"
#include "scenes/obstacle_field.h"
#include "scenes/scene_map.h"
#include "scenes/scene_folder.h"
#include "scenes/texture_decode.h"
#include "test_util.h"

namespace fs = std::filesystem;
using namespace mjnav;
using namespace mjnav::scenes;

namespace {

GeneratedScene GenerateStyled(const std::string& style, uint64_t seed, const fs::path& out,
                              const std::string& name) {
  GeneratorParams params;
  params.style = style;
  return GenerateSceneFolder(params, *OpenCatalog("primitives"), {}, seed, name, out);
}

// Name of the geom a horizontal ray from `from` along `dir` hits first, or "".
std::string FirstHit(const mjModel* m, const mjData* d, const Eigen::Vector3d& from,
                     const Eigen::Vector2d& dir) {
  const mjtNum p[3] = {from.x(), from.y(), from.z()}, v[3] = {dir.x(), dir.y(), 0};
  int geom = -1;
  mj_ray(m, d, p, v, nullptr, 1, -1, &geom);
  const char* name = geom >= 0 ? mj_id2name(m, mjOBJ_GEOM, geom) : nullptr;
  return name ? name : "";
}

}  // namespace

TEST_CASE("a realistic house has ceilings simulate hides, a lamp per room and windows", "[scenes]") {
  auto out = testing::FreshDir("realistic");
  GeneratedScene scene = GenerateStyled(kStyleRealistic, 11, out, "house");
  const SceneSpec spec = ReadSceneSpec(out / "house" / kSceneJson);
  CHECK(spec.style == kStyleRealistic);
  ModelPtr model = LoadMjcf(out / "house" / kSceneXml);
  DataPtr data = MakeData(model.get());
  const mjModel* m = model.get();
  CHECK(m->nlight == int(spec.rooms.size()));
  for (const Room& r : spec.rooms) {
    const std::string ceiling = "ceiling" + std::to_string(r.id);
    const int g = mj_name2id(m, mjOBJ_GEOM, ceiling.c_str());
    INFO(ceiling);
    REQUIRE(g >= 0);
    CHECK(m->geom_group[g] == 3);  // simulate shows groups 0-2 by default
    // From the room's middle at camera height, straight up meets the ceiling at wall height.
    const Eigen::Vector2d c((r.rect.x0 + r.rect.x1) / 2, (r.rect.y0 + r.rect.y1) / 2);
    const mjtNum p[3] = {c.x() + 0.5, c.y() + 0.5, spec.grid.camera_height}, up[3] = {0, 0, 1};
    int hit = -1;
    const double dist = mj_ray(m, data.get(), p, up, nullptr, 1, -1, &hit);
    CHECK(hit == g);
    CHECK(dist == Approx(spec.wall_height - spec.grid.camera_height).margin(1e-6));
  }
  // Every exterior stretch long enough has a window; through it the backdrop, below it the sill.
  REQUIRE(spec.windows.size() >= 3);
  for (const Window& w : spec.windows) {
    // Between the inner face (5 cm from the centreline) and furniture (2 cm further in).
    const Eigen::Vector2d inside = w.center - 0.06 * w.outward;
    INFO("window at " << w.center.transpose());
    CHECK(FirstHit(m, data.get(), {inside.x(), inside.y(), (w.sill + w.top) / 2}, w.outward)
              .find("_outside") != std::string::npos);
    CHECK(FirstHit(m, data.get(), {inside.x(), inside.y(), w.sill / 2}, w.outward)
              .rfind("room", 0) == 0);
  }
  // The grid sees the same floor plan in both styles.
  GeneratedScene flat = GenerateStyled(kStyleFlat, 11, out, "flat");
  CHECK(flat.graph.num_nodes() == scene.graph.num_nodes());
  CHECK(flat.spec.objects.size() == scene.spec.objects.size());
  fs::remove_all(out);
}

TEST_CASE("map.png draws every doorway as a gap: lintels are not walls in the agent's way", "[scenes]") {
  auto out = testing::FreshDir("map_doors");
  GeneratedScene scene = GenerateStyled(kStyleRealistic, 11, out, "house");
  ModelPtr model = LoadMjcf(out / "house" / kSceneXml);
  const double ppm = 48;
  const Canvas map = DrawSceneMap(scene.spec, scene.graph, model.get(), ppm);
  // The map's frame (scene_map.cpp): 0.6 m margin around the geometry, a 34 px title above.
  DataPtr data = MakeData(model.get());
  const GridParams& grid = scene.spec.grid;
  const Rect b = ObstacleField(model.get(), data.get(), grid.step_height, grid.agent_height, 0.5, 0.0).bounds();
  auto pixel = [&](const Eigen::Vector2d& p) {
    return map.At(int((p.x() - b.x0 + 0.6) * ppm), int(34 + (b.y1 + 0.6 - p.y()) * ppm));
  };
  const Rgb wall = {70, 70, 75};
  REQUIRE(scene.spec.doors.size() >= 2);
  for (const Door& d : scene.spec.doors) {
    INFO("door at " << d.center.transpose());
    // A lintel spans it (the test means something) but does not block the agent.
    bool lintel = false;
    for (const Wall& w : scene.spec.walls) {
      const Eigen::Vector2d ab = w.b - w.a;
      const double t = (d.center - w.a).dot(ab) / ab.squaredNorm();
      if (t > 0 && t < 1 && (w.a + t * ab - d.center).norm() < 0.06 && w.base > 0) {  // a half-wall: off the line
        lintel = true;
        CHECK_FALSE(BlocksAgent(w, grid));
      }
    }
    CHECK(lintel);
    // Beside the door's centre (a node's dot may sit on it), across the opening: no wall grey.
    const Eigen::Vector2d along = d.along_x ? Eigen::Vector2d(0.3, 0) : Eigen::Vector2d(0, 0.3);
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(d.center + along), Eigen::Vector2d(d.center - along)})
      CHECK(pixel(p) != wall);
  }
  // Nothing wall-grey outside the house's walls (the backdrops behind windows stuck out before).
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const Wall& w : scene.spec.walls)
    for (const Eigen::Vector2d& c : w.Corners()) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  int outside = 0;
  for (int y = 34; y < map.height() - 26; ++y)
    for (int x = 0; x < map.width(); ++x) {
      const Eigen::Vector2d p(x / ppm + b.x0 - 0.6, b.y1 + 0.6 - (y - 34) / ppm);
      const bool beyond = (p.array() < lo.array() - 0.1).any() || (p.array() > hi.array() + 0.1).any();
      outside += beyond && map.At(x, y) == wall;
    }
  CHECK(outside == 0);
  fs::remove_all(out);
}

TEST_CASE("the flat style gives the bytes of houses generated before styles existed", "[scenes]") {
  auto out = testing::FreshDir("flat");
  GenerateStyled(kStyleFlat, 5, out, "house");
  // Recorded from the generator as it was before styles (the 8 demo houses of seed 0 were
  // also compared file by file): only the version in scene.xml's header may change this.
  CHECK(SceneFolderHash(out / "house") == "7915c506067e42de");
  const Json spec = ReadJsonFile(out / "house" / kSceneJson);
  CHECK_FALSE(spec.contains("style"));
  CHECK_FALSE(spec.contains("windows"));
  CHECK_FALSE(fs::exists(out / "house" / "textures"));
  CHECK(ReadFile(out / "house" / kSceneXml).find("ceiling") == std::string::npos);
  fs::remove_all(out);
}

TEST_CASE("a model's texture and texture coordinates are kept, the image shrunk to 128 px", "[scenes]") {
  auto dir = testing::FreshDir("textured_model");
  Canvas image(300, 200);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 300; ++x)
      image.SetPixel(x, y, ((x / 30 + y / 30) % 2) ? Rgb{250, 250, 250} : Rgb{20, 20, 20});
  image.WritePng(dir / "checker.png");
  WriteFileAtomic(dir / "box.mtl", "newmtl painted\nKd 1 1 1\nmap_Kd checker.png\nnewmtl plain\nKd 0.5 0.2 0.2\n");
  WriteFileAtomic(dir / "box.obj",
                  "mtllib box.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\n"
                  "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                  "usemtl painted\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\nusemtl plain\nf 1 2 6\nf 1 6 5\n");
  Mesh mesh = LoadMeshFile(dir / "box.obj");
  REQUIRE(mesh.parts.size() == 2);
  const MeshPart& painted = mesh.parts[0].texture.empty() ? mesh.parts[1] : mesh.parts[0];
  const MeshPart& plain = mesh.parts[0].texture.empty() ? mesh.parts[0] : mesh.parts[1];
  CHECK(painted.texture.width == 128);
  CHECK(painted.texture.height == 85);
  CHECK(painted.uvs.size() == painted.vertices.size());
  CHECK(plain.texture.empty());
  CHECK(plain.uvs.empty());
  // The texture coordinates reach the OBJ MuJoCo reads.
  const std::string obj = PartToObj(painted);
  CHECK(obj.find("vt 1 1") != std::string::npos);
  CHECK(obj.find("f 1/1 2/2 3/3") != std::string::npos);
  // A texture file that is missing or not an image leaves the part in its colour.
  WriteFileAtomic(dir / "checker.png", "not a png");
  Mesh broken = LoadMeshFile(dir / "box.obj");
  for (const MeshPart& p : broken.parts) CHECK(p.texture.empty());
  CHECK(DecodeTexture("").empty());
  fs::remove_all(dir);
}

TEST_CASE("textures: a header's claimed size is checked before decoding, files outside the model's folder are not read",
          "[scenes]") {
  auto dir = testing::FreshDir("texture_limits");
  // A PNG signature and an IHDR chunk claiming 18900 x 18900 pixels: 1 GB if decoded.
  std::string png = "\x89PNG\r\n\x1a\n";
  png += std::string("\0\0\0\x0dIHDR", 8);
  for (uint32_t side : {18900u, 18900u})
    for (int shift : {24, 16, 8, 0}) png += char((side >> shift) & 0xff);
  png += std::string("\x08\x02\0\0\0", 5) + std::string(4, '\0');
  CHECK(DecodeTexture(png).empty());
  // An empty IDAT chunk: stb_image would memcpy from a null buffer (found by fuzz_texture).
  std::string empty_idat = "\x89PNG\r\n\x1a\n";
  empty_idat += std::string("\0\0\0\x0dIHDR\0\0\0\x08\0\0\0\x08\x08\x02\0\0\0", 21) + std::string(4, '\0');
  empty_idat += std::string("\0\0\0\0IDAT", 8) + std::string(4, '\0') + std::string("\0\0\0\0IEND", 8) + std::string(4, '\0');
  CHECK(PngChunkProblem(empty_idat) == "an empty IDAT chunk");
  CHECK(DecodeTexture(empty_idat).empty());
  CHECK(PngChunkProblem(png).empty());
  // The same texture beside the model is read; named by "../" or by an absolute path, not.
  Canvas image(40, 40);
  image.WritePng(dir / "outside.png");
  fs::create_directories(dir / "model");
  fs::copy_file(dir / "outside.png", dir / "model" / "inside.png");
  const std::string obj = "mtllib box.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nusemtl m\nf 1/1 2/2 3/3\n";
  WriteFileAtomic(dir / "model" / "box.obj", obj);
  for (const auto& [texture, read] : {std::pair<std::string, bool>{"inside.png", true}, {"../outside.png", false},
                                      {(dir / "outside.png").string(), false}}) {
    WriteFileAtomic(dir / "model" / "box.mtl", "newmtl m\nKd 1 1 1\nmap_Kd " + texture + "\n");
    const Mesh mesh = LoadMeshFile(dir / "model" / "box.obj");
    REQUIRE(mesh.parts.size() == 1);
    CHECK(mesh.parts[0].texture.empty() == !read);
  }
  fs::remove_all(dir);
}
