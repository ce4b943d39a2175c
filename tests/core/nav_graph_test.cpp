#include "core/nav_graph.h"

#include <catch2/catch.hpp>

#include "core/error.h"

using namespace mjnav;

namespace {

// A w x h lattice with the points in `blocked` removed; all moves between free points open.
NavGraph Lattice(int w, int h, int views, std::vector<std::pair<int, int>> blocked = {}) {
  GridParams p;
  p.views = views;
  std::vector<uint8_t> free(w * h, 1);
  for (auto [i, j] : blocked) free[j * w + i] = 0;
  return BuildLatticeGraph(p, Eigen::Vector2d(0, 0), w, h, free,
                           [](const Eigen::Vector2d&, const Eigen::Vector2d&) { return true; });
}

}  // namespace

TEST_CASE("translations follow the heading for K = 4, 6, 8", "[core]") {
  using Off = std::array<int, 2>;
  CHECK(TranslationOffset(4, 0, kMoveForward) == Off{1, 0});
  CHECK(TranslationOffset(4, 0, kMoveBack) == Off{-1, 0});
  CHECK(TranslationOffset(4, 0, kMoveLeft) == Off{0, 1});
  CHECK(TranslationOffset(4, 0, kMoveRight) == Off{0, -1});
  CHECK(TranslationOffset(4, 1, kMoveForward) == Off{0, 1});
  CHECK(TranslationOffset(8, 1, kMoveForward) == Off{1, 1});
  CHECK(TranslationOffset(6, 1, kMoveForward) == Off{1, 1});   // 60 deg -> 45
  CHECK(TranslationOffset(6, 2, kMoveForward) == Off{-1, 1});  // 120 deg -> 135
  CHECK(TranslationOffset(12, 1, kMoveForward) == Off{1, 1});  // 30 deg -> 45
}

TEST_CASE("K rotations return to the start state, forward then back returns", "[core]") {
  for (int views : {4, 6, 8, 12}) {
    NavGraph g = Lattice(6, 5, views, {{2, 2}});
    REQUIRE(g.num_nodes() == 29);
    for (int s = 0; s < g.num_states(); ++s) {
      int ccw = s, cw = s;
      for (int k = 0; k < views; ++k) {
        ccw = g.Step(ccw, kRotateCcw);
        cw = g.Step(cw, kRotateCw);
      }
      CHECK(ccw == s);
      CHECK(cw == s);
      int fwd = g.Next(s, kMoveForward);
      if (fwd >= 0) {
        CHECK(g.HeadingOf(fwd) == g.HeadingOf(s));
        CHECK(g.Next(fwd, kMoveBack) == s);
      }
      int left = g.Next(s, kMoveLeft);
      if (left >= 0) CHECK(g.Next(left, kMoveRight) == s);
    }
  }
}

TEST_CASE("collisions stay, stop keeps the state", "[core]") {
  NavGraph g = Lattice(3, 1, 4);
  int start = g.StateOf(g.FindNode(2, 0), 0);  // east end, facing east
  CHECK(g.Next(start, kMoveForward) == -1);
  CHECK(g.Step(start, kMoveForward) == start);
  CHECK(g.Step(start, kStop) == start);
  CHECK(g.Next(start, kMoveBack) == g.StateOf(g.FindNode(1, 0), 0));
}

TEST_CASE("only the largest connected component is kept", "[core]") {
  // Column 2 fully blocked splits a 6x3 lattice into 2x3 and 3x3.
  NavGraph g = Lattice(6, 3, 4, {{2, 0}, {2, 1}, {2, 2}});
  CHECK(g.num_nodes() == 9);
  CHECK(g.FindNode(0, 0) == -1);
  CHECK(g.FindNode(3, 0) >= 0);
}

TEST_CASE("graph JSON round trip and field errors", "[core]") {
  NavGraph g = Lattice(4, 4, 6, {{1, 1}});
  Json j = g.ToJson();
  NavGraph back = NavGraph::FromJson(JsonField(j, "navgraph.json"));
  CHECK(back.transitions() == g.transitions());
  CHECK(back.num_nodes() == g.num_nodes());
  j["next"].erase(0);
  REQUIRE_THROWS_WITH(NavGraph::FromJson(JsonField(j, "navgraph.json")),
                      Catch::Contains("navgraph.json: next: has") && Catch::Contains("expected"));
  Json k = g.ToJson();
  k["params"]["cell"] = 0.7;
  REQUIRE_THROWS_WITH(NavGraph::FromJson(JsonField(k, "navgraph.json")),
                      Catch::Contains("params") && Catch::Contains("cell: 0.7 is outside [0.25, 0.5]"));
}

TEST_CASE("grid parameters are validated with the field named", "[core]") {
  GridParams p;
  p.cell = 0.2;
  REQUIRE_THROWS_WITH(p.Validate(), Catch::Contains("cell: 0.2 is outside [0.25, 0.5]"));
  p = GridParams();
  p.views = 5;
  REQUIRE_THROWS_WITH(p.Validate(), Catch::Contains("views: 5 is not one of 4, 6, 8, 12"));
  CHECK_NOTHROW(GridParams().Validate());
}
