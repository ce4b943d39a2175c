#include "results/bench_shard.h"

#include "benchmark/episode_records.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/machine.h"

namespace mjnav::results {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFormat = "mjnav bench shard";
constexpr int kVersion = 1;

}  // namespace

std::string RunFingerprint(const std::string& run) {
  if (run.empty()) return "";
  ContentHash hash;
  if (fs::is_regular_file(run)) hash.Add(ReadFile(run));  // a TorchScript module
  for (const char* name : {"checkpoint.pt", "best.pt"})
    if (fs::is_regular_file(fs::path(run) / name)) {
      hash.Add(name);
      hash.Add(ReadFile(fs::path(run) / name));
    }
  return hash.Hex();
}

std::string ShardTasksHash(const fs::path& dir) {
  const fs::path file = dir / "tasks.json";
  MJNAV_CHECK(fs::is_regular_file(file), file.string() << ": no such file (every shard writes the suite's tasks.json)");
  ContentHash hash;
  hash.Add(ReadFile(file));
  return hash.Hex();
}

Json BenchShardJson(const Shard& shard, const BenchSettings& s, const std::string& tasks_hash,
                    const benchmark::SplitScenes& scenes, const std::vector<BenchAgent>& agents,
                    const std::vector<size_t>& task_indices, const std::string& command, double wall_s) {
  Json j = {{"format", kFormat}, {"version", kVersion}, {"software_version", MJNAV_VERSION},
            {"shard", {{"index", shard.index}, {"count", shard.count}}}, {"settings", BenchSettingsJson(s)},
            {"tasks_hash", tasks_hash}, {"scenes", Json::array()}, {"agents", Json::array()},
            {"command", command}, {"wall_time_s", wall_s}, {"working_dir", fs::current_path().string()}};
  for (size_t k = 0; k < scenes.names.size(); ++k)
    j["scenes"].push_back({{"name", scenes.names[k]}, {"scene_hash", scenes.data[k].scene_hash}});
  for (const BenchAgent& a : agents) {
    Json agent = {{"label", a.label}, {"agent", a.outcome.agent}, {"runs", a.outcome.runs},
                  {"fingerprints", Json::array()}, {"episodes", Json::array()}, {"full_budget", Json::array()}};
    for (size_t r = 0; r < a.outcome.runs.size(); ++r) {
      agent["fingerprints"].push_back(RunFingerprint(a.outcome.runs[r]));
      for (const char* part : {"episodes", "full_budget"}) {
        const auto& list = std::string(part) == "episodes" ? a.outcome.episodes : a.outcome.full_budget;
        Json records = Json::array();
        if (r < list.size())
          for (size_t e = 0; e < list[r].size(); ++e) records.push_back(benchmark::EpisodeRecord(list[r][e], task_indices[e]));
        agent[part].push_back(records);
      }
    }
    j["agents"].push_back(agent);
  }
  const MachineInfo machine = ThisMachine();
  j["machine"] = {{"cpu", machine.cpu}, {"cpus", machine.cpus}};
  return j;
}

BenchShardRecord ReadBenchShard(const fs::path& dir) {
  const fs::path file = dir / kBenchShardFile;
  MJNAV_CHECK(fs::is_regular_file(file),
              file.string() << ": no such file (not the output of mjnav bench --shard I/N"
                            << (fs::exists(dir / "results.json") ? "; this is a finished unsharded bench" : "") << ")");
  BenchShardRecord record{dir, {}, ReadJsonFile(file), {}};
  const JsonField root(record.root, file.string());
  if (root["format"].String() != kFormat) root["format"].Fail(std::string("expected \"") + kFormat + "\"");
  if (root["version"].Int() != kVersion)
    root["version"].Fail("this mjnav reads shard version " + std::to_string(kVersion));
  record.shard.count = root["shard"]["count"].Int(1, 1000000);
  record.shard.index = root["shard"]["index"].Int(0, record.shard.count - 1);
  record.shard.source = file.string();
  // Every member a merge compares or reads, checked here by name and type (the rest of the
  // merge reads them with .at(), never with an unchecked operator[]).
  root.AllowOnly({"format", "version", "software_version", "shard", "settings", "tasks_hash", "scenes", "agents",
                  "command", "wall_time_s", "working_dir", "machine"});
  root["software_version"].String();
  record.settings = ReadBenchSettings(root["settings"]);
  root["tasks_hash"].String();
  constexpr size_t kMaxCount = 10000;  // scenes, agents, runs: far more than any bench has
  const JsonField scenes = root["scenes"], agents = root["agents"];
  if (scenes.Size() > kMaxCount) scenes.Fail("more than " + std::to_string(kMaxCount) + " scenes");
  for (size_t k = 0; k < scenes.Size(); ++k) {
    scenes[k].AllowOnly({"name", "scene_hash"});
    scenes[k]["name"].String();
    scenes[k]["scene_hash"].String();
  }
  if (agents.Size() == 0 || agents.Size() > kMaxCount) agents.Fail("expected 1 to " + std::to_string(kMaxCount) + " agents");
  for (size_t k = 0; k < agents.Size(); ++k) {
    const JsonField agent = agents[k];
    agent.AllowOnly({"label", "agent", "runs", "fingerprints", "episodes", "full_budget"});
    agent["label"].String();
    agent["agent"].String();
    const size_t runs = agent["runs"].Size();
    if (runs == 0 || runs > kMaxCount) agent["runs"].Fail("expected 1 to " + std::to_string(kMaxCount) + " runs");
    for (const char* list : {"runs", "fingerprints", "episodes", "full_budget"}) {
      if (agent[list].Size() != runs) agent[list].Fail("expected one entry per run (" + std::to_string(runs) + ")");
      for (size_t r = 0; r < runs; ++r)
        if (std::string(list) == "runs" || std::string(list) == "fingerprints") agent[list][r].String();
        else agent[list][r].Size();
    }
  }
  for (const char* text : {"command", "working_dir"})
    if (root.Has(text)) root[text].String();
  if (root.Has("wall_time_s")) root["wall_time_s"].NonNegativeNumber();
  return record;
}

void ReadShardEpisodes(const BenchShardRecord& shard, size_t a, size_t r, bool full_budget,
                       const std::vector<benchmark::Task>& tasks, const benchmark::SplitScenes& scenes,
                       const benchmark::EpisodeSettings& settings, benchmark::TaskGoalsCache& goals,
                       std::vector<benchmark::EpisodeResult>& episodes, std::vector<char>& filled) {
  const fs::path file = shard.dir / kBenchShardFile;
  const JsonField list = JsonField(shard.root, file.string())["agents"][a][full_budget ? "full_budget" : "episodes"][r];
  const std::vector<const dataset::Dataset*> pointers = scenes.pointers();
  for (size_t e = 0; e < list.Size(); ++e) {
    size_t task = 0;
    benchmark::EpisodeResult episode = benchmark::ReadEpisodeRecord(list[e], tasks, pointers, &task);
    if (!shard.shard.Mine((long long)(task)))
      list[e]["task"].Fail("task " + std::to_string(task) + " is not one of shard " + shard.shard.ToString() + "'s");
    if (filled[task]) list[e]["task"].Fail("task " + std::to_string(task) + " appears twice");
    const std::string difference = benchmark::ReplayDifference(pointers, episode, settings, goals);
    if (!difference.empty())
      list[e].Fail("the episode of task " + std::to_string(task) + " is not what its actions give: " + difference);
    filled[task] = 1;
    episodes[task] = std::move(episode);
  }
}

}  // namespace mjnav::results
