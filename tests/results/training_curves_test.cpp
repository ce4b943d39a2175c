// Training curves from a baseline's log.csv: the actor-critic rows only, in percent; a
// damaged log fails naming the file and line.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "results/training_curves.h"

namespace mjnav::results {
namespace {

std::filesystem::path WriteLog(const std::string& name, const std::string& text) {
  auto file = std::filesystem::temp_directory_path() / ("mjnav_results_test_" + name + ".csv");
  std::ofstream(file) << text;
  return file;
}

const char* kHeader = "phase,update,loss,policy,value,entropy,ce,aux,accuracy,episodes,success_rate,spl,return\n";

TEST_CASE("training curves take the actor-critic rows with episodes, in percent") {
  auto file = WriteLog("curves", std::string(kHeader) +
                                     "1,10,1.4,0,0,1.6,1.4,0,0.38,93,1.000000,1.000000,16.4\n"  // expert episodes
                                     "2,10,0.5,0.1,0.2,1.2,0.9,0,0.5,12,0.250000,0.125000,3.0\n"
                                     "2,20,0.5,0.1,0.2,1.2,0.9,0,0.5,0,,,\n"  // no episode ended
                                     "2,30,0.4,0.1,0.2,1.1,0.8,0,0.6,10,0.500000,0.400000,5.0\n");
  const auto curves = ActorCriticTrainingCurves(file);
  REQUIRE(curves.size() == 2);
  CHECK(curves[0].agent == "success rate");
  CHECK(curves[0].x == std::vector<double>{10, 30});
  CHECK(curves[0].mean == std::vector<double>{25, 50});
  CHECK(curves[1].mean == std::vector<double>{12.5, 40});
  const auto svg = std::filesystem::temp_directory_path() / "mjnav_results_test_curves.svg";
  std::filesystem::remove(svg);
  WriteTrainingCurves(file, svg, "TD-A3C (cpu)");
  std::ifstream in(svg);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("TD-A3C (cpu): training episodes") != std::string::npos);
  CHECK(text.substr(text.size() - 7) == "</svg>\n");
}

TEST_CASE("a damaged training log fails naming the file and line") {
  CHECK_THROWS_WITH(ActorCriticTrainingCurves(WriteLog("short", std::string(kHeader) + "2,10,0.5\n")),
                    Catch::Contains("mjnav_results_test_short.csv:2: 3 fields, the header has 13"));
  CHECK_THROWS_WITH(ActorCriticTrainingCurves(WriteLog("text", std::string(kHeader) +
                                                                   "2,10,0.5,0.1,0.2,1.2,0.9,0,0.5,12,high,0.1,3.0\n")),
                    Catch::Contains("mjnav_results_test_text.csv:2: success_rate: 'high' is not a number"));
  CHECK_THROWS_WITH(ActorCriticTrainingCurves(WriteLog("neonav", "stage,epoch,step,loss\n")),
                    Catch::Contains("no column 'phase' (not an actor-critic training log)"));
}

}  // namespace
}  // namespace mjnav::results
