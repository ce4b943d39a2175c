// Curves on hand-made episodes; the SVG plots and trajectory maps are complete documents.

#include <catch2/catch.hpp>

#include "results/curves.h"
#include "results/svg_plot.h"
#include "results/trajectory_map.h"
#include "support/lattice_dataset.h"

namespace mjnav::results {
namespace {

dataset::Dataset Line() { return testing::LatticeDataset(6, 1, {}, "line"); }

benchmark::EpisodeResult Episode(bool success, int actions) {
  benchmark::EpisodeResult e;
  e.success = success;
  e.actions.assign(size_t(actions), kMoveForward);
  return e;
}

TEST_CASE("success over the step budget counts successes within each budget") {
  auto sr = SuccessByBudget({Episode(true, 0), Episode(true, 2), Episode(true, 4), Episode(false, 5)}, 5);
  REQUIRE(sr.size() == 5);
  CHECK(sr[0] == Approx(25));  // budget 1: the episode that began inside the goal region
  CHECK(sr[1] == Approx(50));
  CHECK(sr[2] == Approx(50));
  CHECK(sr[3] == Approx(75));
  CHECK(sr[4] == Approx(75));
}

TEST_CASE("success over the distance threshold looks along the whole path") {
  dataset::Dataset d = Line();  // nodes 0.5 m apart along +x, 4 headings, state = node * 4 + heading
  benchmark::EpisodeResult a, b;
  a.task = {0, 0, 5 * 4, "g"};          // target: the last node, heading 0
  a.states = {0, 4, 8};                 // got within 1.5 m
  b.task = {0, 0, 5 * 4, "g"};
  b.states = {0, 4, 8, 12, 16};         // got within 0.5 m
  auto sr = SuccessByThreshold({&d}, {a, b}, {0.25, 0.5, 1.0, 1.5, 2.5}, 90);
  CHECK(sr == std::vector<double>{0, 50, 50, 100, 100});
  b.states = {0, 4, 8, 12, 18};         // the nearest state faces away (180 deg): no success at 0.5
  CHECK(SuccessByThreshold({&d}, {a, b}, {0.5}, 90) == std::vector<double>{0});
}

TEST_CASE("curves over runs: mean and sample standard deviation, CSV rows") {
  Curve c = CurveOverRuns("a", {1, 2}, {{10, 20}, {30, 20}});
  CHECK(c.mean == std::vector<double>{20, 20});
  CHECK(c.std[0] == Approx(14.1421356));
  CHECK(c.std[1] == Approx(0));
  CHECK(CurvesCsv({c}, "x") == "agent,x,sr_fraction_mean,sr_fraction_std\n\"a\",1,0.2000,0.1414\n\"a\",2,0.2000,0.0000\n");
}

TEST_CASE("plots and maps are whole SVG documents with every series") {
  Curve a = CurveOverRuns("random <1>", {1, 2, 3}, {{0, 10, 20}});
  Curve b = CurveOverRuns("oracle", {1, 2, 3}, {{50, 100, 100}, {40, 100, 100}});
  std::string svg = LinePlotSvg({a, b}, {"title", "x", "y"});
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(svg.find("random &lt;1&gt;") != std::string::npos);
  CHECK(svg.find("<polygon") != std::string::npos);  // the band of the two-seed curve
  dataset::Dataset d = Line();
  std::string map = TrajectoryMapSvg(d, {0, 0, 20, "g"}, {{"oracle", {0, 4, 8, 12, 16, 20}, true}}, {"t", "", 1.0});
  CHECK(map.find("oracle (5 actions, success)") != std::string::npos);
  CHECK(map.find("<path d=\"M") != std::string::npos);  // the ends of the corridor are walls
  CHECK(map.find("</svg>") != std::string::npos);
}

}  // namespace
}  // namespace mjnav::results
