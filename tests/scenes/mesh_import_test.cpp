#include "scenes/mesh_import.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "core/atomic_file.h"
#include "test_util.h"

using namespace mjnav;
using namespace mjnav::scenes;

namespace {

// A UV sphere as OBJ text: many triangles, one material.
std::string SphereObj(int rings, int segments) {
  std::string s;
  for (int r = 0; r <= rings; ++r)
    for (int k = 0; k < segments; ++k) {
      double t = M_PI * r / rings, p = 2 * M_PI * k / segments;
      s += "v " + std::to_string(std::sin(t) * std::cos(p)) + " " + std::to_string(std::sin(t) * std::sin(p)) +
           " " + std::to_string(std::cos(t)) + "\n";
    }
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      int a = r * segments + k + 1, b = r * segments + (k + 1) % segments + 1;
      int c = a + segments, d = b + segments;
      s += "f " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b) + "\n";
      s += "f " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
    }
  return s;
}

}  // namespace

TEST_CASE("an OBJ with no triangles is refused by name", "[scenes]") {
  auto dir = testing::FreshDir("no_triangles");
  WriteFileAtomic(dir / "lines.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2\nl 2 3\n");
  REQUIRE_THROWS_WITH(LoadMeshFile(dir / "lines.obj"),
                      Catch::StartsWith((dir / "lines.obj").string() + ": has no triangles"));
  REQUIRE_THROWS_WITH(LoadMeshFile(dir / "absent.obj"), Catch::Contains("cannot read mesh"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("models over the triangle limit are refused, within it they are simplified", "[scenes]") {
  auto dir = testing::FreshDir("triangle_limit");
  WriteFileAtomic(dir / "sphere.obj", SphereObj(60, 80));
  MeshLimits tight;
  tight.max_triangles = 1000;
  REQUIRE_THROWS_WITH(LoadMeshFile(dir / "sphere.obj", tight),
                      Catch::Contains("over the limit of 1000; refusing to load it"));
  MeshLimits small_file;
  small_file.max_file_bytes = 100;
  REQUIRE_THROWS_WITH(LoadMeshFile(dir / "sphere.obj", small_file), Catch::Contains("over the limit of 100"));
  Mesh mesh = LoadMeshFile(dir / "sphere.obj");
  int before = mesh.num_triangles();
  CHECK(before > 9000);
  SimplifyMesh(mesh, 500);
  CHECK(mesh.num_triangles() <= 750);
  CHECK(mesh.num_triangles() >= 100);
  auto [lo, hi] = mesh.Bounds();
  CHECK(hi.x() - lo.x() == Approx(2.0).epsilon(0.05));  // shape kept
  std::filesystem::remove_all(dir);
}

TEST_CASE("flat parts are made acceptable to MuJoCo", "[scenes]") {
  Mesh quad;
  quad.parts.resize(1);
  quad.parts[0].vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  quad.parts[0].indices = {0, 1, 2, 0, 2, 3};
  CHECK(quad.MakeMujocoCompatible() == 0);
  CHECK(quad.num_triangles() == 4);  // front plus 1 mm back faces
}

TEST_CASE("a whole scene keeps its nodes, per-vertex colours split the faces by colour", "[scenes]") {
  auto dir = testing::FreshDir("mesh_nodes");
  // A PLY with two red and two green triangles (no material colour at all).
  WriteFileAtomic(dir / "coloured.ply",
                  "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
                  "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 4\n"
                  "property list uchar int vertex_indices\nend_header\n"
                  "0 0 0 255 0 0\n1 0 0 255 0 0\n1 1 0 255 0 0\n"
                  "0 0 1 0 255 0\n1 0 1 0 255 0\n1 1 1 0 255 0\n"
                  "3 0 1 2\n3 2 1 0\n3 3 4 5\n3 5 4 3\n");
  Mesh m = LoadMeshFileByNode(dir / "coloured.ply");
  REQUIRE(m.parts.size() == 2);
  int red = 0, green = 0;
  for (const auto& p : m.parts) {
    CHECK(p.num_triangles() == 2);
    red += p.color[0] > 0.9f && p.color[1] < 0.1f;
    green += p.color[1] > 0.9f && p.color[0] < 0.1f;
  }
  CHECK(red == 1);
  CHECK(green == 1);
  // OBJ shapes are nodes, named.
  WriteFileAtomic(dir / "two.obj", "o sofa\nv 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\no wall\nv 0 0 1\nv 1 0 1\nv 1 1 1\nf 4 5 6\n");
  Mesh two = LoadMeshFileByNode(dir / "two.obj");
  REQUIRE(two.parts.size() == 2);
  CHECK(two.parts[0].node == "sofa");
  CHECK(two.parts[1].node == "wall");
  std::filesystem::remove_all(dir);
}
