// The free-space geodesic Habitat's SPL reads: the straight line in an open room, around a
// wall's end where one is in the way, the moves' length in a corridor one node wide.

#include <catch2/catch.hpp>

#include "benchmark/free_space_geodesic.h"
#include "benchmark/scene_graph.h"
#include "support/lattice_dataset.h"

namespace mjnav::benchmark {
namespace {

int NodeAt(const dataset::Dataset& d, int i, int j) {
  for (int n = 0; n < d.num_nodes(); ++n)
    if (d.node_lattice[n] == std::array<int, 2>{i, j}) return n;
  return -1;
}

TEST_CASE("free-space geodesic: the straight line in an open room") {
  dataset::Dataset d = testing::LatticeDataset(9, 7);  // 4 m x 3 m at 0.5 m
  const int target = NodeAt(d, 0, 0);
  const std::vector<double> free = FreeSpaceGeodesicTo(d, {target}), grid = GeodesicTo(d, target);
  for (int n = 0; n < d.num_nodes(); ++n) {
    INFO("node " << n);
    CHECK(free[n] == Approx((d.node_position[n] - d.node_position[target]).norm()).margin(1e-9));
  }
  const int corner = NodeAt(d, 8, 6);
  CHECK(free[corner] == Approx(5.0));  // 4 x 3 m: 5 m straight, 7 m along the 4-way moves
  CHECK(grid[corner] == Approx(7.0));
}

TEST_CASE("free-space geodesic: around a wall, never shorter than the line or longer than the moves") {
  // A wall at i = 4 from j = 0 to 4 in a 9 x 7 room: the way from (0, 0) to (8, 0) turns at the
  // wall's end, the corner (4, 5) being the nearest free lattice point past it.
  dataset::Dataset d = testing::UShapeDataset();
  const int from = NodeAt(d, 0, 0), to = NodeAt(d, 8, 0);
  const std::vector<double> free = FreeSpaceGeodesicTo(d, {to}), grid = GeodesicTo(d, to);
  for (int n = 0; n < d.num_nodes(); ++n) {
    const double line = (d.node_position[n] - d.node_position[to]).norm();
    CHECK(free[n] >= line - 1e-9);
    CHECK(free[n] <= grid[n] + 1e-9);
  }
  // The U's wall fills i = 3..5, j = 0..4: around (2, 5) and (6, 5), 0.5 m apart at its top.
  const double around = 2 * std::hypot(1.0, 2.5) + 2.0;
  CHECK(free[from] == Approx(around).epsilon(0.02));
  CHECK(free[from] < grid[from] - 1.0);
}

TEST_CASE("free-space geodesic: a corridor one node wide is its moves") {
  dataset::Dataset d = testing::LatticeDataset(6, 3, {{1, 0}, {2, 0}, {3, 0}, {4, 0}, {1, 2}, {2, 2}, {3, 2}, {4, 2}});
  // Rows 0 and 2 blocked between the ends: the only way from (0, 0) to (5, 2) runs along row 1.
  const int from = NodeAt(d, 0, 0), to = NodeAt(d, 5, 2);
  REQUIRE(from >= 0);
  const std::vector<double> free = FreeSpaceGeodesicTo(d, {to});
  // (0, 0) -> (0, 1) -> (5, 1) -> (5, 2) has no shortcut: the squares beside row 1 are not free.
  CHECK(free[from] == Approx(0.5 + 2.5 + 0.5));
}

}  // namespace
}  // namespace mjnav::benchmark
