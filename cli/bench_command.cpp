// mjnav bench: agents on a task suite of a split's scenes; results.json, tasks.json, the
// tables in the paper's layout, the success curves and trajectory maps.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "agent/baseline_config.h"
#include "agent/baseline_policy.h"
#include "agent/neonav_policy.h"
#include "agent/torchscript_policy.h"
#include "benchmark/basic_policies.h"
#include "benchmark/episodes.h"
#include "benchmark/split.h"
#include "benchmark/task_sampler.h"
#include "benchmark/tasks_file.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/json_io.h"
#include "core/machine.h"
#include "core/progress.h"
#include "results/bench_outputs.h"
#include "results/tables.h"
#include "scenes/scene_folder.h"

namespace mjnav::cli {
namespace {

namespace fs = std::filesystem;

struct BenchFlags {
  std::string data, split, suite = "cross-scene", stop = "on", out, tasks_file, scene_dir;
  std::string command;  // as given, for run_info.json
  bool suite_given = false;
  std::vector<std::string> agents;
  benchmark::SamplerParams sampler;
  benchmark::EpisodeSettings episodes;
  int threshold_steps = 40;
  int maps = 5;
};

/// An agent as given to --agent: random, oracle, or NeoNav runs (one per training seed).
struct AgentSpec {
  std::string label;
  std::string kind;               // random, oracle, neonav, td-a3c, ...
  std::vector<std::string> runs;  // empty for random and oracle
};

/// What --agent takes: random, oracle, or KIND:RUN_DIR[,RUN_DIR...] for a learned agent.
std::string AgentChoices() {
  std::string s = "random, oracle";
  for (const auto& k : agent::LearnedAgents()) s += ", " + k + ":RUN_DIR[,RUN_DIR...]";
  return s + ", torchscript:MODEL.pt[,MODEL.pt...]";
}

std::vector<AgentSpec> ParseAgents(const std::vector<std::string>& agents) {
  MJNAV_CHECK(!agents.empty(), "--agent: give at least one (" << AgentChoices() << ")");
  std::vector<AgentSpec> specs;
  for (const auto& a : agents) {
    if (a == "random" || a == "oracle") {
      specs.push_back({a, a, {}});
      continue;
    }
    const size_t colon = a.find(':');
    const std::string kind = a.substr(0, colon);
    const auto& kinds = agent::LearnedAgents();
    MJNAV_CHECK(colon != std::string::npos && colon + 1 < a.size() &&
                    (kind == "torchscript" || std::find(kinds.begin(), kinds.end(), kind) != kinds.end()),
                "--agent " << a << ": expected " << AgentChoices());
    AgentSpec s{a, kind, {}};
    std::stringstream in(a.substr(colon + 1));
    for (std::string run; std::getline(in, run, ',');) {
      if (kind == "torchscript") {
        MJNAV_CHECK(fs::is_regular_file(run), "--agent " << a << ": " << run << ": no such file (a TorchScript module)");
        s.runs.push_back(run);
        continue;
      }
      const bool trained = kind.rfind("neonav", 0) == 0 ? fs::exists(fs::path(run) / "checkpoint.pt")
                                            : fs::exists(fs::path(run) / "best.pt") || fs::exists(fs::path(run) / "checkpoint.pt");
      MJNAV_CHECK(trained, "--agent " << a << ": " << run << ": no checkpoint.pt");
      s.runs.push_back(run);
    }
    specs.push_back(s);
  }
  return specs;
}

std::unique_ptr<benchmark::Policy> MakePolicy(const AgentSpec& spec, const std::string& run,
                                              const benchmark::SplitScenes& scenes) {
  if (spec.kind == "random") return benchmark::MakeRandomPolicy();
  if (spec.kind == "oracle") return benchmark::MakeOraclePolicy(scenes.pointers());
  if (spec.kind == "neonav" || spec.kind == "neonav-semantic") {
    auto policy = agent::LoadNeoNavPolicy(run, scenes.files);
    MJNAV_CHECK(policy->semantic_goals() == (spec.kind == "neonav-semantic"),
                "--agent " << spec.label << ": " << run << " is " << policy->name() << " (give it as "
                           << (policy->semantic_goals() ? "neonav-semantic" : "neonav") << ":RUN)");
    return policy;
  }
  if (spec.kind == "torchscript") return agent::LoadTorchScriptPolicy(run, scenes.files);
  return agent::LoadBaselinePolicy(run, scenes.files, spec.kind);
}

std::vector<benchmark::Task> MakeSuite(const std::string& suite, const benchmark::Split& split,
                                       const benchmark::SplitScenes& scenes, const benchmark::SamplerParams& params) {
  if (suite == "reversed") return benchmark::ReversedSuite(scenes.pointers(), params);
  if (suite == "semantic") return benchmark::SemanticSuite(scenes.pointers(), params);
  if (suite == "cross-target") {
    std::vector<std::vector<int>> trained;
    for (const auto& name : scenes.names) {
      trained.emplace_back();
      auto it = split.targets.find(name);
      if (it != split.targets.end())
        for (const auto& t : it->second) trained.back().push_back(t.state);
    }
    return benchmark::CrossTargetSuite(scenes.pointers(), trained, params);
  }
  return benchmark::CrossSceneSuite(scenes.pointers(), params);
}

/// The suite's name in titles; `detail` adds what its groups are.
std::string SuiteTitle(const std::string& suite, bool detail) {
  if (suite == "reversed") return "Reversed cross-scene";
  if (suite == "cross-target")
    return detail ? "Cross-target (novel targets in training scenes, by actions from the nearest trained target)"
                  : "Cross-target";
  if (suite == "semantic")
    return detail ? "Semantic goals (a category label; success within the semantic step radius of its views)"
                  : "Semantic goals";
  return "Cross-scene";
}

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
    for (const scenes::Wall& w : scenes::ReadSceneSpec(dir / scenes::kSceneJson).walls) {
      const auto corners = w.Corners();
      walls[k].emplace_back(corners.begin(), corners.end());
    }
  }
  return walls;
}

/// How the run was made, for the report: software, command, seeds, split and dataset hashes,
/// machine, wall time. Kept out of results.json, which stays the same bytes on any machine.
Json RunInfo(const BenchFlags& f, const benchmark::SplitScenes& scenes, double wall_s) {
  Json info = {{"software_version", MJNAV_VERSION}, {"command", f.command}, {"seed", f.sampler.seed},
               {"suite", f.suite}, {"stop", f.stop}, {"wall_time_s", wall_s},
               {"working_dir", fs::current_path().string()}};
  ContentHash split_hash;
  split_hash.Add(ReadFile(f.split));
  info["split"] = {{"file", fs::absolute(f.split).string()}, {"hash", split_hash.Hex()}};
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

void RunBench(BenchFlags f) {
  const auto started = std::chrono::steady_clock::now();
  std::vector<AgentSpec> specs = ParseAgents(f.agents);
  f.episodes.stop = f.stop == "on";
  f.episodes.seed = f.sampler.seed;
  f.episodes.semantic_steps = f.sampler.semantic_steps;
  f.sampler.success_distance = f.episodes.success_distance;
  f.sampler.success_angle_deg = f.episodes.success_angle_deg;
  if (!f.tasks_file.empty()) {
    const std::string suite = benchmark::TasksFileSuite(f.tasks_file);
    MJNAV_CHECK(!f.suite_given || f.suite == suite,
                "--suite " << f.suite << ": " << f.tasks_file << " holds " << suite
                           << " tasks (--tasks runs the suite it was written for; drop --suite)");
    f.suite = suite;
  }
  const benchmark::Split split = benchmark::ReadSplit(f.split);
  const benchmark::SplitScenes scenes =
      benchmark::LoadSplitScenes(split, f.split, f.data, benchmark::ScenesOfSuite(f.suite));
  const std::vector<benchmark::Task> tasks = !f.tasks_file.empty()
                                                 ? benchmark::ReadTasksFile(f.tasks_file, scenes.names, scenes.pointers())
                                                 : MakeSuite(f.suite, split, scenes, f.sampler);
  const bool semantic = f.suite == "semantic";
  // Every agent is built (its checkpoints loaded and checked) before anything is written.
  std::vector<std::vector<std::unique_ptr<benchmark::Policy>>> policies;
  for (const auto& spec : specs) {
    policies.emplace_back();
    for (const auto& run : spec.runs.empty() ? std::vector<std::string>{""} : spec.runs) {
      policies.back().push_back(MakePolicy(spec, run, scenes));
      const benchmark::Policy& policy = *policies.back().back();
      MJNAV_CHECK(!semantic || policy.semantic_goals(),
                  "--agent " << spec.label << ": " << policy.name()
                             << " takes target views as goals, not the semantic suite's category labels");
      MJNAV_CHECK(semantic || policy.view_goals(),
                  "--agent " << spec.label << ": " << policy.name() << " takes category labels as goals (--suite "
                             << "semantic), not the " << f.suite << " suite's target views");
    }
  }
  OutputDir out(f.out, "--out");
  WriteJsonFile(fs::path(f.out) / "tasks.json", benchmark::TasksJson(tasks, scenes.names, scenes.pointers(), f.suite));

  // The full-budget episodes for the distance-threshold curve: stop off, --threshold-steps.
  benchmark::EpisodeSettings full = f.episodes;
  full.stop = false;
  full.full_budget = true;
  full.max_steps = f.threshold_steps;

  std::vector<results::AgentScores> table;
  std::vector<results::AgentEpisodes> agents;
  Json results = {{"suite", f.suite}, {"stop", f.episodes.stop}, {"max_steps", f.episodes.max_steps},
                  {"success_distance", f.episodes.success_distance}, {"success_angle_deg", f.episodes.success_angle_deg},
                  {"semantic_steps", f.episodes.semantic_steps}, {"seed", f.sampler.seed}, {"agents", Json::array()}};
  for (size_t a = 0; a < specs.size(); ++a) {
    const AgentSpec& spec = specs[a];
    results::AgentScores scores{spec.label, {}};
    results::AgentEpisodes mine{spec.label, spec.runs.empty() ? std::vector<std::string>{""} : spec.runs, {}, {}};
    for (size_t r = 0; r < mine.runs.size(); ++r) {
      const std::string& run = mine.runs[r];
      const std::unique_ptr<benchmark::Policy>& policy = policies[a][r];
      // Rows are named by what the runs are (NeoNav or an ablation); seeds of one agent agree.
      MJNAV_CHECK(run == mine.runs[0] || policy->name() == mine.agent,
                  "--agent " << spec.label << ": " << run << " is " << policy->name() << ", " << mine.runs[0] << " is "
                             << mine.agent << " (the runs of one agent are its training seeds)");
      scores.agent = mine.agent = policy->name();
      {
        ProgressBar bar(policy->name() + " " + f.suite, f.episodes.max_steps, "steps");
        mine.episodes.push_back(benchmark::RunEpisodes(scenes.pointers(), tasks, *policy, f.episodes, &bar));
        bar.Finish();
      }
      if (!semantic) {
        ProgressBar bar(policy->name() + " threshold curve", full.max_steps, "steps");
        mine.full_budget.push_back(benchmark::RunEpisodes(scenes.pointers(), tasks, *policy, full, &bar));
        bar.Finish();
      }
      scores.runs.push_back(results::ScoreByGroup(mine.episodes.back()));
      Json list = Json::array();
      for (const auto& e : mine.episodes.back()) list.push_back(EpisodeJson(e, scenes));
      results["agents"].push_back({{"agent", mine.agent}, {"spec", spec.label}, {"run", run}, {"episodes", list}});
    }
    // Two --agent flags naming the same kind of run get their first run folder (or place) added.
    for (const auto& earlier : agents)
      if (earlier.agent == mine.agent)
        scores.agent = mine.agent += " [" + (mine.runs[0].empty() ? "#" + std::to_string(agents.size() + 1)
                                                                   : fs::path(mine.runs[0]).filename().string()) + "]";
    table.push_back(scores);
    agents.push_back(std::move(mine));
  }
  WriteJsonFile(fs::path(f.out) / "results.json", results);
  // Columns: the suite's groups in the order the tasks first name them.
  std::vector<std::string> groups;
  for (const auto& t : tasks)
    if (std::find(groups.begin(), groups.end(), t.group) == groups.end()) groups.push_back(t.group);
  std::string caption = SuiteTitle(f.suite, true) + ", stop " + f.stop + ", " +
                        (f.tasks_file.empty() ? std::to_string(f.sampler.tasks_per_group) + " tasks per group"
                                              : std::to_string(tasks.size()) + " tasks from " + f.tasks_file) +
                        ", at most " + std::to_string(f.episodes.max_steps) + " steps";
  std::vector<results::TextTable> tables = results::PaperTables(table, groups, caption, semantic);
  if (f.episodes.stop)
    tables.push_back(results::StopTable(table, SuiteTitle(f.suite, false) + ", stop on: how the agents stop"));
  WriteJsonFile(fs::path(f.out) / "scores.json", results::ScoresJson(table, groups));
  const std::string md = results::MarkdownTables(tables);
  WriteFileAtomic(fs::path(f.out) / "table.md", md);
  WriteFileAtomic(fs::path(f.out) / "table.html", results::HtmlTables(tables));
  WriteFileAtomic(fs::path(f.out) / "table.tex", results::LatexTables(tables));
  WriteFileAtomic(fs::path(f.out) / "table.csv", results::CsvTable(table, groups));
  results::WriteCurves(f.out, scenes.pointers(), agents,
                       {f.episodes.max_steps, f.threshold_steps, f.episodes.success_angle_deg,
                        SuiteTitle(f.suite, false) + ", stop " + f.stop});
  const std::vector<results::WallPolygons> walls = SceneWalls(f.scene_dir, scenes);
  results::WriteMaps(f.out, scenes.pointers(), scenes.names, tasks, agents, f.maps, f.episodes.success_distance,
                     &walls);
  WriteJsonFile(fs::path(f.out) / "run_info.json", RunInfo(f, scenes, SecondsSince(started)));
  out.Keep();
  std::printf("%s", md.c_str());
  std::printf("wrote %s/: results.json, scores.json, tasks.json, table.md/.html/.tex/.csv, curve_steps.svg/.csv%s, maps/\n", f.out.c_str(),
              semantic ? "" : ", curve_threshold.svg/.csv");
}

}  // namespace

void SetupBenchCommand(CLI::App& app) {
  auto f = std::make_shared<BenchFlags>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Score agents on a task suite of a split (the paper's protocol): success rate and SPL per\n"
               "category or distance bin, results.json with every episode, curves and trajectory maps");
  cmd->add_option("--data", f->data, "folder of dataset files")->required();
  cmd->add_option("--split", f->split, "split.json")->required();
  cmd->add_option("--agent", f->agents,
                  "random, oracle, or KIND:RUN_DIR[,RUN_DIR...] with KIND neonav, neonav-semantic, td-a3c, td-a3c-u, "
                  "gated-lstm-a3c, i2a or td-semantic (several runs = seeds), or torchscript:MODEL.pt[,MODEL.pt...] for a "
                  "TorchScript module of your own (README \"Bring your own agent\"); repeatable")
      ->required();
  cmd->add_option("--suite", f->suite,
                  "cross-scene (target views in the test scenes by category), cross-target (novel target views "
                  "in the training scenes by actions from the nearest trained target), reversed (cross-scene "
                  "with start and target swapped), semantic (a category label as the goal)")
      ->check(CLI::IsMember(benchmark::SuiteNames()))
      ->capture_default_str();
  cmd->add_option("--stop", f->stop, "on: success iff stop inside the goal region; off: success on entering it")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_option("--tasks-per-group", f->sampler.tasks_per_group, "tasks per category or distance bin")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--novel-targets", f->sampler.novel_targets, "cross-target: novel target views over the five bins")
      ->check(CLI::Range(5, 100000))
      ->capture_default_str();
  cmd->add_option("--max-steps", f->episodes.max_steps, "actions per episode at most")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--success-distance", f->episodes.success_distance, "goal region radius, m")
      ->check(FiniteRange(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--success-angle", f->episodes.success_angle_deg, "goal region heading tolerance, degrees")
      ->check(FiniteRange(0.0, 180.0))
      ->capture_default_str();
  cmd->add_option("--semantic-steps", f->sampler.semantic_steps,
                  "semantic: success within this many actions of a view of the category (starts lie further)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--threshold-steps", f->threshold_steps, "steps of the success-vs-distance-threshold curve (stop off)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--maps", f->maps, "trajectory maps to draw (the first task of each group)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--scene-dir", f->scene_dir,
                  "folder of the scene folders the datasets were rendered from: trajectory maps draw their "
                  "real walls (scenes whose hash differs, and scans, show the lattice's blocked moves)");
  cmd->add_option("--seed", f->sampler.seed, "seed of the tasks and of stochastic agents")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--tasks", f->tasks_file,
                  "run the tasks of a tasks.json written by an earlier bench (its suite; checked against the "
                  "data's hashes)");
  cmd->add_option("--out", f->out, "results folder")->required();
  cmd->callback([f, cmd] {
    f->command = CommandLineOf(*cmd);
    f->suite_given = cmd->count("--suite") > 0;
    RunBench(*f);
  });
}

}  // namespace mjnav::cli
