#include "results/bench_folder.h"

#include <algorithm>
#include <cstdio>

#include "benchmark/task_sampler.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/machine.h"
#include "results/tables.h"
#include "scenes/scene_folder.h"

namespace mjnav::results {
namespace {

namespace fs = std::filesystem;

std::string Absolute(const std::string& path) { return path.empty() ? "" : fs::absolute(path).lexically_normal().string(); }

Json EpisodeJson(const benchmark::EpisodeResult& e, const benchmark::SplitScenes& scenes) {
  const auto& d = scenes.data[size_t(e.task.scene)];
  Json j = {{"scene", scenes.names[size_t(e.task.scene)]}, {"group", e.task.group}, {"start", e.task.start},
            {"target", e.task.target}, {"start_name", d.name[e.task.start]}, {"target_name", d.name[e.task.target]},
            {"actions", e.actions}, {"states", e.states}, {"success", e.success}, {"collisions", e.collisions},
            {"path_m", e.path_m}, {"geodesic_m", e.geodesic_m}, {"shortest_actions", e.shortest_actions}};
  if (e.task.goal_label >= 0) j["goal"] = benchmark::SemanticCategories()[size_t(e.task.goal_label)];
  return j;
}

/// The walls of each scene whose folder is in `scene_dir` with the dataset's scene hash (so
/// the map shows the house that was rendered); none for the others (scans, other folders).
std::vector<results::WallPolygons> SceneWalls(const std::string& scene_dir, const benchmark::SplitScenes& scenes) {
  std::vector<results::WallPolygons> walls(scenes.names.size());
  if (scene_dir.empty()) return walls;
  for (size_t k = 0; k < scenes.names.size(); ++k) {
    const fs::path dir = fs::path(scene_dir) / scenes.names[k];
    if (!fs::exists(dir / scenes::kSceneJson)) continue;
    if (scenes::SceneFolderHash(dir) != scenes.data[k].scene_hash) {
      std::fprintf(stderr, "warning: %s is not the scene %s was rendered from (another scene hash): "
                   "its map shows the lattice instead\n", dir.c_str(), scenes.names[k].c_str());
      continue;
    }
    const scenes::SceneSpec spec = scenes::ReadSceneSpec(dir / scenes::kSceneJson);
    for (const scenes::Wall& w : spec.walls) {
      if (!scenes::BlocksAgent(w, spec.grid)) continue;  // lintels: the doorways stay open
      const auto corners = w.Corners();
      walls[k].emplace_back(corners.begin(), corners.end());
    }
  }
  return walls;
}

}  // namespace

void BenchSettings::Resolve() {
  episodes.stop = stop == "on";
  episodes.seed = sampler.seed;
  episodes.semantic_steps = sampler.semantic_steps;
  episodes.region.heading = benchmark::ParseHeadingTest(goal_heading, "--goal-heading");
  sampler.region = episodes.region;
}

Json BenchSettingsJson(const BenchSettings& s) {
  return {{"data", Absolute(s.data)}, {"split", Absolute(s.split)}, {"suite", s.suite}, {"stop", s.stop},
          {"tasks_file", s.tasks_file}, {"scene_dir", Absolute(s.scene_dir)},
          {"tasks_per_group", s.sampler.tasks_per_group}, {"novel_targets", s.sampler.novel_targets},
          {"max_steps", s.episodes.max_steps}, {"success_distance", s.episodes.region.radius_m},
          {"success_angle_deg", s.episodes.region.angle_deg}, {"goal_heading", s.goal_heading},
          {"semantic_steps", s.sampler.semantic_steps}, {"threshold_steps", s.threshold_steps}, {"maps", s.maps}, {"seed", s.sampler.seed}};
}

benchmark::EpisodeSettings BenchSettings::FullBudgetEpisodes() const {
  benchmark::EpisodeSettings full = episodes;
  full.stop = false;
  full.full_budget = true;
  full.max_steps = threshold_steps;
  return full;
}

BenchSettings ReadBenchSettings(const JsonField& j) {
  j.AllowOnly({"data", "split", "suite", "stop", "tasks_file", "scene_dir", "tasks_per_group", "novel_targets",
               "max_steps", "success_distance", "success_angle_deg", "goal_heading", "semantic_steps", "threshold_steps", "maps",
               "seed"});
  BenchSettings s;
  s.data = j["data"].String();
  s.split = j["split"].String();
  s.suite = j["suite"].String();
  const auto& suites = benchmark::SuiteNames();
  if (std::find(suites.begin(), suites.end(), s.suite) == suites.end()) j["suite"].Fail("unknown suite " + s.suite);
  s.stop = j["stop"].String();
  if (s.stop != "on" && s.stop != "off") j["stop"].Fail("expected on or off, got " + s.stop);
  s.tasks_file = j["tasks_file"].String();
  s.scene_dir = j["scene_dir"].String();
  // The ranges of bench's flags: a record cannot ask for more than a command line can.
  s.sampler.tasks_per_group = j["tasks_per_group"].Int(1, 1000000);
  s.sampler.novel_targets = j["novel_targets"].Int(5, 100000);
  s.episodes.max_steps = j["max_steps"].Int(1, 100000);
  s.episodes.region.radius_m = j["success_distance"].NumberIn(0, 100);
  s.episodes.region.angle_deg = j["success_angle_deg"].NumberIn(0, 180);
  s.goal_heading = j["goal_heading"].String();
  if (s.goal_heading != "strict" && s.goal_heading != "inclusive")
    j["goal_heading"].Fail("expected strict or inclusive, got " + s.goal_heading);
  s.sampler.semantic_steps = j["semantic_steps"].Int(0, 1000);
  s.threshold_steps = j["threshold_steps"].Int(1, 100000);
  s.maps = j["maps"].Int(0, 1000);
  s.sampler.seed = j["seed"].UInt64();
  s.Resolve();
  return s;
}

std::string SuiteTitle(const std::string& suite, bool detail) {
  if (suite == "reversed") return "Reversed cross-scene";
  if (suite == "cross-target")
    return detail ? "Cross-target (novel targets in training scenes, by actions from the nearest trained target)"
                  : "Cross-target";
  if (suite == "trained")
    return detail ? "Trained targets (the training scenes' trained target views: the memorisation case)"
                  : "Trained targets";
  if (suite == "semantic")
    return detail ? "Semantic goals (a category label; success within the semantic step radius of its views)"
                  : "Semantic goals";
  return "Cross-scene";
}

std::string WriteBenchResults(const fs::path& out, const BenchSettings& s, const benchmark::SplitScenes& scenes,
                              const std::vector<benchmark::Task>& tasks, std::vector<BenchAgent> agents) {
  const bool semantic = s.suite == "semantic";
  std::vector<results::AgentScores> table;
  std::vector<results::AgentEpisodes> outcomes;
  Json results = {{"suite", s.suite}, {"stop", s.episodes.stop}, {"max_steps", s.episodes.max_steps},
                  {"success_distance", s.episodes.region.radius_m}, {"success_angle_deg", s.episodes.region.angle_deg},
                  {"goal_heading", s.goal_heading}, {"semantic_steps", s.episodes.semantic_steps}, {"seed", s.sampler.seed}, {"agents", Json::array()}};
  for (BenchAgent& a : agents) {
    results::AgentEpisodes& mine = a.outcome;
    results::AgentScores scores{mine.agent, {}};
    for (size_t r = 0; r < mine.runs.size(); ++r) {
      scores.runs.push_back(results::ScoreByGroup(mine.episodes[r]));
      Json list = Json::array();
      for (const auto& e : mine.episodes[r]) list.push_back(EpisodeJson(e, scenes));
      results["agents"].push_back({{"agent", mine.agent}, {"spec", a.label}, {"run", mine.runs[r]}, {"episodes", list}});
    }
    // Two --agent flags naming the same kind of run get their first run folder (or place) added.
    for (const auto& earlier : outcomes)
      if (earlier.agent == mine.agent)
        scores.agent = mine.agent += " [" + (mine.runs[0].empty() ? "#" + std::to_string(outcomes.size() + 1)
                                                                   : fs::path(mine.runs[0]).filename().string()) + "]";
    table.push_back(scores);
    outcomes.push_back(std::move(mine));
  }
  WriteJsonFile(out / "results.json", results);
  // Columns: the suite's groups in the order the tasks first name them.
  std::vector<std::string> groups;
  for (const auto& t : tasks)
    if (std::find(groups.begin(), groups.end(), t.group) == groups.end()) groups.push_back(t.group);
  std::string caption = SuiteTitle(s.suite, true) + ", stop " + s.stop + ", " +
                        (s.tasks_file.empty() ? std::to_string(s.sampler.tasks_per_group) + " tasks per group"
                                              : std::to_string(tasks.size()) + " tasks from " + s.tasks_file) +
                        ", at most " + std::to_string(s.episodes.max_steps) + " steps";
  std::vector<results::TextTable> tables = results::PaperTables(table, groups, caption, semantic);
  if (s.episodes.stop)
    tables.push_back(results::StopTable(table, SuiteTitle(s.suite, false) + ", stop on: how the agents stop"));
  WriteJsonFile(out / "scores.json", results::ScoresJson(table, groups));
  const std::string md = results::MarkdownTables(tables);
  WriteFileAtomic(out / "table.md", md);
  WriteFileAtomic(out / "table.html", results::HtmlTables(tables));
  WriteFileAtomic(out / "table.tex", results::LatexTables(tables));
  WriteFileAtomic(out / "table.csv", results::CsvTable(table, groups));
  results::WriteCurves(out, scenes.pointers(), outcomes,
                       {s.episodes.max_steps, s.threshold_steps, s.episodes.region.angle_deg, s.episodes.region.heading,
                        SuiteTitle(s.suite, false) + ", stop " + s.stop});
  const std::vector<results::WallPolygons> walls = SceneWalls(s.scene_dir, scenes);
  results::WriteMaps(out, scenes.pointers(), scenes.names, tasks, outcomes, s.maps, s.episodes.region.radius_m,
                     &walls);
  return md;
}

Json BenchRunInfo(const BenchSettings& s, const std::string& command, const benchmark::SplitScenes& scenes,
                  double wall_s) {
  Json info = {{"software_version", MJNAV_VERSION}, {"command", command}, {"seed", s.sampler.seed},
               {"suite", s.suite}, {"stop", s.stop}, {"wall_time_s", wall_s},
               {"working_dir", fs::current_path().string()}};
  ContentHash split_hash;
  split_hash.Add(ReadFile(s.split));
  info["split"] = {{"file", fs::absolute(s.split).string()}, {"hash", split_hash.Hex()}};
  info["scenes"] = Json::array();
  for (size_t k = 0; k < scenes.data.size(); ++k) {
    const dataset::Dataset& d = scenes.data[k];
    Json objects = Json::object();
    for (const auto& o : d.objects) objects[o.category] = objects.value(o.category, 0) + 1;
    info["scenes"].push_back({{"name", scenes.names[k]}, {"file", fs::absolute(scenes.files[k]).string()},
                              {"scene_hash", d.scene_hash}, {"nodes", int(d.node_position.size())},
                              {"states", d.num_states()}, {"objects", objects}});
  }
  const MachineInfo machine = ThisMachine();
  info["machine"] = {{"cpu", machine.cpu}, {"cpus", machine.cpus}};
  return info;
}

}  // namespace mjnav::results
