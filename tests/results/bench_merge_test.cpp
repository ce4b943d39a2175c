// A bench and its shards in the library (results/bench_run.h, results/bench_merge.h): the
// merge of a sharded run writes the files of the unsharded one byte for byte, and refuses a
// missing shard, a shard given twice and an episode its actions do not give.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "benchmark/basic_policies.h"
#include "benchmark/split.h"
#include "benchmark/tasks_file.h"
#include "core/atomic_file.h"
#include "core/json_io.h"
#include "dataset/native_format.h"
#include "results/bench_merge.h"
#include "results/bench_run.h"
#include "support/lattice_dataset.h"

using namespace mjnav;
namespace fs = std::filesystem;

namespace {

std::string Read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Two test scenes (a U-shaped corridor and an open lattice), a split of them, and a tasks file
/// of 14 tasks in two groups: the inputs of a cross-scene bench.
fs::path MakeInputs(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mjnav_bench_merge_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "data");
  std::vector<dataset::Dataset> scenes = {testing::UShapeDataset("u0"), testing::LatticeDataset(6, 5, {{2, 2}}, "l1")};
  benchmark::Split split;
  for (dataset::Dataset& d : scenes) {
    d.scene_hash = "hash-" + d.scene;
    dataset::WriteDatasetFile(dir / "data" / (d.scene + ".h5"), d);
    split.test.push_back(d.scene);
    split.scene_hash[d.scene] = d.scene_hash;
  }
  benchmark::WriteSplit(dir / "split.json", split);
  std::vector<benchmark::Task> tasks;
  for (int k = 0; k < 14; ++k) {
    const int scene = k % 2;
    const int n = scenes[size_t(scene)].num_states();
    tasks.push_back({scene, (7 * k + 3) % n, (11 * k + 5) % n, k < 7 ? "Table" : "Couch", -1});
  }
  std::vector<const dataset::Dataset*> pointers = {&scenes[0], &scenes[1]};
  WriteJsonFile(dir / "tasks.json", benchmark::TasksJson(tasks, {"u0", "l1"}, pointers, "cross-scene"));
  return dir;
}

results::BenchRunOptions Options(const fs::path& dir, const std::string& out, const std::string& shard) {
  results::BenchRunOptions o;
  o.s.data = (dir / "data").string();
  o.s.split = (dir / "split.json").string();
  o.s.tasks_file = (dir / "tasks.json").string();
  o.s.maps = 0;
  o.s.episodes.max_steps = 30;
  o.s.threshold_steps = 20;
  o.out = (dir / out).string();
  o.shard = ParseShard(shard);
  return o;
}

/// Random and oracle, as `mjnav bench --agent random --agent oracle` gives them.
std::vector<results::BenchAgentSource> Agents() {
  return {{"random", {""}, [](const std::string&, const benchmark::SplitScenes&) { return benchmark::MakeRandomPolicy(); }},
          {"oracle", {""}, [](const std::string&, const benchmark::SplitScenes& scenes) {
             return benchmark::MakeOraclePolicy(scenes.pointers(), 0);
           }}};
}

}  // namespace

TEST_CASE("a bench merged from its shards writes the unsharded bench's files byte for byte") {
  const fs::path dir = MakeInputs("identity");
  results::RunBench(Options(dir, "whole", "0/1"), Agents());
  results::RunBench(Options(dir, "s0", "0/2"), Agents());
  results::RunBench(Options(dir, "s1", "1/2"), Agents());
  CHECK(fs::exists(dir / "s0" / "shard.json"));
  CHECK_FALSE(fs::exists(dir / "s0" / "results.json"));  // a shard leaves no tables that look final
  const results::BenchMergeReport r = results::MergeBenchShards({{(dir / "s1").string(), (dir / "s0").string()},
                                                                (dir / "merged").string(), "test", false});
  CHECK(r.shards == 2);
  for (const char* file : {"results.json", "scores.json", "table.md", "table.csv", "tasks.json", "curve_steps.csv"}) {
    INFO(file);
    REQUIRE(fs::exists(dir / "whole" / file));
    CHECK(Read(dir / "merged" / file) == Read(dir / "whole" / file));
  }
  CHECK(r.table_md == Read(dir / "whole" / "table.md"));
}

TEST_CASE("the merge refuses a missing shard, a shard given twice and a forged episode") {
  const fs::path dir = MakeInputs("refusals");
  results::RunBench(Options(dir, "s0", "0/2"), Agents());
  results::RunBench(Options(dir, "s1", "1/2"), Agents());
  const std::string s0 = (dir / "s0").string(), s1 = (dir / "s1").string();
  CHECK_THROWS_WITH(results::MergeBenchShards({{s0}, (dir / "m1").string(), "", false}),
                    Catch::Contains("shard 1/2 missing"));
  CHECK_FALSE(fs::exists(dir / "m1" / "results.json"));
  CHECK_THROWS_WITH(results::MergeBenchShards({{s0, s0}, (dir / "m2").string(), "", false}),
                    Catch::Contains("a shard given twice"));
  // A shard whose first random-walk episode claims a success its actions do not give.
  Json j = ParseJson(Read(dir / "s1" / "shard.json"), "shard.json");
  Json& episode = j["agents"][0]["episodes"][0][0];
  episode["success"] = !episode["success"].get<bool>();
  WriteJsonFile(dir / "s1" / "shard.json", j);
  CHECK_THROWS_WITH(results::MergeBenchShards({{s0, s1}, (dir / "m3").string(), "", false}),
                    Catch::Contains("shard.json") && Catch::Contains("is not what its actions give"));
  CHECK_FALSE(fs::exists(dir / "m3" / "results.json"));
}
