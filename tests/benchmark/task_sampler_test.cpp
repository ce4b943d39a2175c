// The start sampler: 15% +- 2% of tasks have a geodesic/euclidean ratio in [1, 1.1], seeded.

#include <catch2/catch.hpp>

#include "benchmark/scene_graph.h"
#include "benchmark/task_sampler.h"
#include "support/lattice_dataset.h"

namespace mjnav::benchmark {
namespace {

TEST_CASE("15% +- 2% of sampled tasks have a distance ratio in [1, 1.1]") {
  dataset::Dataset d = testing::UShapeDataset();
  std::vector<const dataset::Dataset*> scenes = {&d};
  std::vector<Goal> targets = {{0, {0}, -1}, {0, {d.num_states() - 1}, -1}, {0, {d.num_states() / 2}, -1}};
  SamplerParams params;
  params.tasks_per_group = 1000;
  Rng rng = ChildRng(1, 2);
  auto tasks = SampleTasks(scenes, targets, 1000, "g", params, rng);
  REQUIRE(tasks.size() == 1000);
  int easy = 0;
  for (const auto& t : tasks) {
    std::vector<double> geo = GeodesicTo(d, d.node[t.target]);
    double r = DistanceRatio(d, geo, t.start, t.target);
    REQUIRE(r >= 1.0 - 1e-9);
    CHECK(!InGoalRegion(d, t.start, t.target, 1.0, 90.0));  // no task is solved where it starts
    easy += r <= 1.1;
  }
  CHECK(std::abs(easy / 1000.0 - 0.15) <= 0.02);
  // Seeded: the same seed gives the same tasks.
  Rng again = ChildRng(1, 2);
  auto same = SampleTasks(scenes, targets, 1000, "g", params, again);
  for (size_t i = 0; i < tasks.size(); ++i) CHECK((same[i].start == tasks[i].start && same[i].target == tasks[i].target));
}

TEST_CASE("the reversed suite swaps start and target of the cross-scene tasks") {
  dataset::Dataset d = testing::UShapeDataset();
  for (const auto& category : CrossSceneCategories()) {
    dataset::ObjectRecord o;
    o.id = int(d.objects.size());
    o.category = category;
    d.objects.push_back(o);
  }
  for (int k = 0; k < 5; ++k) d.visibility.push_back({d.num_states() - 1 - 8 * k, k, 0.1f, {0, 0, 1, 1}, 1.0f, true});
  SamplerParams params;
  params.tasks_per_group = 40;
  auto forward = CrossSceneSuite({&d}, params);
  auto reversed = ReversedSuite({&d}, params);
  REQUIRE(forward.size() == 200);
  REQUIRE(reversed.size() == forward.size());
  for (size_t i = 0; i < forward.size(); ++i) {
    CHECK(reversed[i].start == forward[i].target);
    CHECK(reversed[i].target == forward[i].start);
    CHECK(reversed[i].group == forward[i].group);
  }
}

TEST_CASE("a suite that cannot find enough tasks says how many it found and why") {
  // A straight corridor: every start has ratio 1, none above 1.1.
  dataset::Dataset d = testing::LatticeDataset(6, 1, {}, "line");
  Rng rng(1);
  CHECK_THROWS_WITH(SampleTasks({&d}, {{0, {0}, -1}}, 100, "Table", {}, rng),
                    Catch::Contains("Table: found 18 start states with a geodesic/euclidean ratio in [1, 1.1] and 0 above it"));
  dataset::Dataset empty = d;
  CHECK_THROWS_WITH(CrossSceneSuite({&empty}, {}), Catch::Contains("category Table: no target-view candidates in the 1 test scenes"));
}

}  // namespace
}  // namespace mjnav::benchmark
