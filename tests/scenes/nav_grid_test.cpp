#include "scenes/nav_grid.h"

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "scenes/mujoco_model.h"
#include "scenes/ray_probe.h"
#include "test_util.h"

using namespace mjnav;
using namespace mjnav::scenes;

namespace {

ModelPtr Compile(const std::string& xml, const std::string& name) {
  auto dir = testing::FreshDir(name);
  WriteFileAtomic(dir / "scene.xml", xml);
  return LoadMjcf(dir / "scene.xml");
}

// A 4 x 3 m room (walls 0.1 m thick) with a 0.5 m block near one corner.
const char* kRoom = R"(<mujoco>
  <worldbody>
    <geom type="box" pos="2 1.5 -0.01" size="2 1.5 0.01"/>
    <geom type="box" pos="2 -0.05 1.25" size="2.1 0.05 1.25"/>
    <geom type="box" pos="2 3.05 1.25" size="2.1 0.05 1.25"/>
    <geom type="box" pos="-0.05 1.5 1.25" size="0.05 1.6 1.25"/>
    <geom type="box" pos="4.05 1.5 1.25" size="0.05 1.6 1.25"/>
    <geom type="box" pos="3 1 0.3" size="0.25 0.25 0.3"/>
  </worldbody>
</mujoco>)";

}  // namespace

TEST_CASE("navigability keeps the agent radius from every surface", "[scenes]") {
  testing::ThrowingMujocoErrors errors;
  ModelPtr m = Compile(kRoom, "grid_room");
  GridParams p;
  NavGraph g = ComputeNavGraph(m.get(), p, "room");
  // Interior lattice x in {0.5..3.5}, y in {0.5..2.5}: 7 x 5 = 35, minus those within 0.2 m
  // of the block [2.75, 3.25] x [0.75, 1.25]: (3, 1) only at 0.5 m pitch.
  CHECK(g.num_nodes() == 34);
  DataPtr d = MakeData(m.get());
  for (int n = 0; n < g.num_nodes(); ++n)
    CHECK(RayFanClearance(m.get(), d.get(), g.NodePosition(n), p) >= p.agent_radius - 1e-6);
  // Lattice points on the walls or outside the floor are never navigable.
  for (int n = 0; n < g.num_nodes(); ++n) {
    Eigen::Vector2d q = g.NodePosition(n);
    CHECK(q.x() > 0.2);
    CHECK(q.x() < 3.8);
  }
  p.cell = 0.25;
  p.views = 8;
  NavGraph fine = ComputeNavGraph(m.get(), p, "room");
  CHECK(fine.num_nodes() > 3 * g.num_nodes());
}

TEST_CASE("a scene with no navigable node is an error naming the scene", "[scenes]") {
  testing::ThrowingMujocoErrors errors;
  ModelPtr m = Compile(R"(<mujoco><worldbody>
      <geom type="box" pos="0 0 -0.01" size="0.3 0.3 0.01"/>
      <geom type="box" pos="0 0 1" size="0.1 0.1 1"/>
    </worldbody></mujoco>)",
                       "grid_none");
  REQUIRE_THROWS_WITH(ComputeNavGraph(m.get(), GridParams(), "closet"),
                      Catch::StartsWith("closet: no navigable node"));
}
