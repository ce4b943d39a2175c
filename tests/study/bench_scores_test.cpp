// A study's bench scores (study/bench_scores.h): scores.json read per agent, group and seed, the
// agents' roles from the study's spec, and a file that does not list the bench's agents refused.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "core/json_io.h"
#include "study/bench_scores.h"

using namespace mjnav;
using namespace mjnav::study;

namespace fs = std::filesystem;

namespace {

/// A study folder with one bench job whose scores.json lists `agents` (display names), two
/// seeds each, SR `sr` in the Average group.
fs::path StudyWithScores(const std::string& name, const std::vector<std::string>& agents, double sr = 0.5) {
  const fs::path dir = fs::temp_directory_path() / ("mjnav_bench_scores_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "jobs/bench-x/bench");
  Json j = {{"units", "fractions"}, {"groups", {"Average"}}, {"agents", Json::array()}};
  for (const auto& a : agents) {
    Json cell = {{"sr", sr}, {"spl_actions", 0.25}, {"stop_precision", 0.5}, {"stop_recall", nullptr}, {"episodes", 40}};
    j["agents"].push_back({{"agent", a}, {"runs", {{{"Average", cell}}, {{"Average", cell}}}}});
  }
  WriteJsonFile(dir / "jobs/bench-x/bench/scores.json", j);
  return dir;
}

struct Fixture {
  Plan plan;
  BenchJob bench;
  StudySpec spec;
  Fixture() {
    Job job;
    job.kind = "bench";
    job.dir = "jobs/bench-x";
    plan.jobs.push_back(job);
    bench.job = 0;
    bench.agents = {"random", "neo", "semantic"};
    AgentSpec neo, semantic;
    neo.name = "neo";
    neo.agent = "neonav";
    semantic.name = "semantic";
    semantic.agent = "td-semantic";
    semantic.baseline = semantic.label_goals = true;
    spec.agents = {neo, semantic};
  }
};

}  // namespace

TEST_CASE("ReadBench reads each agent's runs and takes its role from the study's spec") {
  Fixture f;
  const fs::path dir = StudyWithScores("ok", {"Random", "NeoNav (cpu)", "TD-Semantic (masks, cpu)"});
  const BenchResult r = ReadBench(dir, f.plan, f.bench, f.spec);
  CHECK(r.dir == "jobs/bench-x/bench");
  REQUIRE(r.groups == std::vector<std::string>{"Average"});
  REQUIRE(r.agents.size() == 3);
  CHECK(r.agents[0].agent == "Random");
  CHECK_FALSE(r.agents[0].baseline);
  CHECK_FALSE(r.agents[1].baseline);
  CHECK(r.agents[2].baseline);  // by the spec's row, not by its display name
  CHECK(r.agents[1].seeds == 2);
  const Cell& c = r.agents[1].cells.at("Average");
  CHECK(c.sr == std::vector<double>{50, 50});
  CHECK(c.spl == std::vector<double>{25, 25});
  CHECK(c.precision[0] == 0.5);
  CHECK(std::isnan(c.recall[0]));  // null: none
  CHECK(c.episodes == 40);
  fs::remove_all(dir);
}

TEST_CASE("ReadBench refuses scores.json whose agents are not the bench's, or whose SR is out of range") {
  Fixture f;
  const fs::path fewer = StudyWithScores("fewer", {"Random", "NeoNav (cpu)"});
  CHECK_THROWS_WITH(ReadBench(fewer, f.plan, f.bench, f.spec),
                    Catch::Contains("scores.json") && Catch::Contains("has 2 agents, the study's bench 3"));
  fs::remove_all(fewer);
  const fs::path wrong = StudyWithScores("range", {"Random", "NeoNav (cpu)", "TD-Semantic"}, 1.5);
  CHECK_THROWS_WITH(ReadBench(wrong, f.plan, f.bench, f.spec), Catch::Contains("sr"));
  fs::remove_all(wrong);
  CHECK_THROWS_WITH(ReadBench(fs::temp_directory_path() / "mjnav_bench_scores_none", f.plan, f.bench, f.spec),
                    Catch::Contains("scores.json"));
}
