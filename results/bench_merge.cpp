#include "results/bench_merge.h"

#include <algorithm>
#include <chrono>
#include <map>

#include "benchmark/split.h"
#include "benchmark/tasks_file.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "results/bench_folder.h"
#include "results/bench_shard.h"

namespace mjnav::results {

namespace {

namespace fs = std::filesystem;

/// `shard` must come from the same bench as `first`: the same software, shard count, settings,
/// tasks, scenes and agents (with the same weights); the error names the member that differs.
void CheckSameBench(const BenchShardRecord& first, const BenchShardRecord& shard) {
  const std::string here = (shard.dir / kBenchShardFile).string(), there = first.dir.string();
  const Json& a = shard.root;
  const Json& b = first.root;
  const auto differs = [&](const std::string& what, const std::string& detail) {
    MJNAV_FAIL(here << ": " << what << " differs from " << there << "'s (" << detail
                    << "): shards of another bench cannot be merged");
  };
  if (a.at("software_version") != b.at("software_version"))
    differs("software_version", a.at("software_version").dump() + " here, " + b.at("software_version").dump() + " there");
  if (a.at("shard").at("count") != b.at("shard").at("count"))
    differs("shard.count", "shard " + a.at("shard").at("index").dump() + "/" + a.at("shard").at("count").dump() + ", shard " +
                               b.at("shard").at("index").dump() + "/" + b.at("shard").at("count").dump() + " there");
  std::string diff = FirstMemberDifference(a.at("settings"), b.at("settings"));
  if (diff.empty()) diff = FirstMemberDifference(b.at("settings"), a.at("settings"));
  if (!diff.empty()) differs("settings", diff);
  if (a.at("tasks_hash") != b.at("tasks_hash")) differs("tasks_hash", "the tasks differ");
  if (a.at("scenes") != b.at("scenes")) differs("scenes", "other scenes or datasets");
  if (a.at("agents").size() != b.at("agents").size())
    differs("agents", std::to_string(a.at("agents").size()) + " agents here, " + std::to_string(b.at("agents").size()) +
                          " there");
  for (size_t k = 0; k < a.at("agents").size(); ++k)
    for (const char* key : {"label", "agent", "runs", "fingerprints"})
      if (a.at("agents").at(k).at(key) != b.at("agents").at(k).at(key))
        differs("agents[" + std::to_string(k) + "]." + key, a.at("agents").at(k).at(key).dump() + " here, " +
                                                                 b.at("agents").at(k).at(key).dump() + " there");
}

}  // namespace

BenchMergeReport MergeBenchShards(const BenchMergeOptions& f) {
  const auto started = std::chrono::steady_clock::now();
  std::vector<BenchShardRecord> shards;
  std::map<int, fs::path> by_index;
  for (const std::string& dir : f.shards)
    MJNAV_CHECK(!IsSameOrInside(f.out, dir) && !IsSameOrInside(dir, f.out),
                "--out " << f.out << ": overlaps the shard folder " << dir << "; merge into another folder");
  RefuseToReplace(f.out, "--out", f.force);
  for (const std::string& dir : f.shards) {
    MJNAV_CHECK(fs::is_directory(dir), dir << ": not a folder (a shard's --out)");
    shards.push_back(ReadBenchShard(dir));
    const BenchShardRecord& shard = shards.back();
    const JsonField root(shard.root, (shard.dir / kBenchShardFile).string());
    if (shard.root.at("tasks_hash") != ShardTasksHash(dir))
      root["tasks_hash"].Fail("does not match " + (fs::path(dir) / "tasks.json").string() +
                              " (changed after the shard ran)");
    CheckSameBench(shards.front(), shard);
    const auto [it, fresh] = by_index.emplace(shard.shard.index, shard.dir);
    MJNAV_CHECK(fresh, dir << ": is shard " << shard.shard.ToString() << ", and so is " << it->second.string()
                           << " (a shard given twice)");
  }
  const int count = shards.front().shard.count;
  std::string missing;
  for (int k = 0; k < count; ++k)
    if (!by_index.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(count);
  MJNAV_CHECK(missing.empty(), "bench merge: shard" << (by_index.size() + 1 < size_t(count) ? "s " : " ") << missing
                                                     << " missing (given " << shards.size() << " of " << count << ")");

  const BenchShardRecord& first = shards.front();
  const fs::path first_file = first.dir / kBenchShardFile;
  const BenchSettings& s = first.settings;
  const benchmark::Split split = benchmark::ReadSplit(s.split);
  const benchmark::SplitScenes scenes =
      benchmark::LoadSplitScenes(split, s.split, s.data, benchmark::ScenesOfSuite(s.suite));
  for (size_t k = 0; k < scenes.names.size(); ++k) {
    const Json& recorded = first.root.at("scenes");
    MJNAV_CHECK(k < recorded.size() && recorded.at(k).at("name") == scenes.names[k] &&
                    recorded.at(k).at("scene_hash") == scenes.data[k].scene_hash,
                scenes.files[k].string() << ": not the dataset the shards ran on (" << first_file.string()
                                         << " records other scenes or scene hashes)");
  }
  const std::string tasks_file = (first.dir / "tasks.json").string();
  const std::vector<benchmark::Task> tasks = benchmark::ReadTasksFile(tasks_file, scenes.names, scenes.pointers());
  const bool semantic = s.suite == "semantic";
  const benchmark::EpisodeSettings full_settings = s.FullBudgetEpisodes();
  benchmark::TaskGoalsCache goals, full_goals;  // the replays' regions, one cache per settings

  std::vector<BenchAgent> agents;
  const Json& agent_list = first.root.at("agents");
  for (size_t a = 0; a < agent_list.size(); ++a) {
    const JsonField agent = JsonField(first.root, first_file.string())["agents"][a];
    BenchAgent merged{agent["label"].String(), {agent["agent"].String(), {}, {}, {}}};
    for (size_t r = 0; r < agent["runs"].Size(); ++r) merged.outcome.runs.push_back(agent["runs"][r].String());
    for (size_t r = 0; r < merged.outcome.runs.size(); ++r) {
      for (bool full_budget : {false, true}) {
        if (full_budget && semantic) continue;
        std::vector<benchmark::EpisodeResult> episodes(tasks.size());
        std::vector<char> filled(tasks.size(), 0);
        for (const BenchShardRecord& shard : shards)
          ReadShardEpisodes(shard, a, r, full_budget, tasks, scenes, full_budget ? full_settings : s.episodes,
                            full_budget ? full_goals : goals, episodes, filled);
        for (size_t t = 0; t < tasks.size(); ++t)
          MJNAV_CHECK(filled[t], (by_index.at(int(t % size_t(count))) / kBenchShardFile).string()
                                     << ": agents[" << a << "]." << (full_budget ? "full_budget" : "episodes") << "["
                                     << r << "]: no episode of task " << t);
        (full_budget ? merged.outcome.full_budget : merged.outcome.episodes).push_back(std::move(episodes));
      }
    }
    agents.push_back(std::move(merged));
  }

  OutputDir out(f.out, "--out");
  WriteFileAtomic(fs::path(f.out) / "tasks.json", ReadFile(tasks_file));
  const std::string md = WriteBenchResults(f.out, s, scenes, tasks, std::move(agents));
  double longest = 0;
  Json parts = Json::array();
  for (int k = 0; k < count; ++k) {
    const BenchShardRecord& shard = *std::find_if(shards.begin(), shards.end(),
                                                 [&](const BenchShardRecord& r) { return r.shard.index == k; });
    longest = std::max(longest, shard.root.value("wall_time_s", 0.0));
    parts.push_back({{"shard", shard.shard.ToString()}, {"dir", fs::absolute(shard.dir).string()},
                     {"command", shard.root.value("command", "")}, {"wall_time_s", shard.root.value("wall_time_s", 0.0)},
                     {"machine", shard.root.contains("machine") ? shard.root.at("machine") : Json::object()}});
  }
  // The wall time of the sharded bench: its longest shard, then the merge.
  Json info = BenchRunInfo(s, f.command, scenes, longest + SecondsSince(started));
  info["shards"] = parts;
  WriteJsonFile(fs::path(f.out) / "run_info.json", info);
  out.Keep();
  return {md, count};
}

}  // namespace mjnav::results
