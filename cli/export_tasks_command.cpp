// mjnav export-tasks: a tasks.json as Habitat episodes (json.gz).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "benchmark/habitat_episodes.h"
#include "benchmark/split.h"
#include "benchmark/task_sampler.h"
#include "benchmark/tasks_file.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace mjnav::cli {
namespace {

namespace fs = std::filesystem;

struct ExportTasksFlags {
  std::string tasks, data, split, format = "habitat", out, scene_dir = "scenes";
  double radius = 1.0;
  bool force = false;
};

void RunExportTasks(const ExportTasksFlags& f) {
  const std::string name = fs::path(f.out).filename().string();
  MJNAV_CHECK(name.size() > 8 && name.compare(name.size() - 8, 8, ".json.gz") == 0,
              "--out " << f.out << ": the episodes are written gzip-compressed, as Habitat reads them: name the file "
                       << "SPLIT.json.gz (e.g. test.json.gz)");
  RefuseToReplace(f.out, "--out", f.force);
  benchmark::Split split = benchmark::ReadSplit(f.split);
  const benchmark::SplitScenes loaded = benchmark::LoadSplitScenes(
      split, f.split, f.data, benchmark::ScenesOfSuite(benchmark::TasksFileSuite(f.tasks)));
  const std::vector<const dataset::Dataset*> scenes = loaded.pointers();
  std::vector<std::string> ids;
  for (const auto& name : loaded.names) ids.push_back(f.scene_dir + "/" + name + ".glb");
  auto tasks = benchmark::ReadTasksFile(f.tasks, loaded.names, scenes);
  const fs::path out(f.out);
  std::optional<OutputDir> folder;  // created when missing, removed again on failure
  if (out.has_parent_path()) folder.emplace(out.parent_path(), "--out");
  benchmark::WriteJsonGz(out, benchmark::HabitatEpisodes(scenes, ids, tasks, f.radius));
  if (folder) folder->Keep();
  std::printf("wrote %s: %zu Habitat episodes\n", f.out.c_str(), tasks.size());
}

}  // namespace

void SetupExportTasksCommand(CLI::App& app) {
  auto f = std::make_shared<ExportTasksFlags>();
  CLI::App* cmd = app.add_subcommand("export-tasks", "Write a tasks.json (mjnav bench) as Habitat episodes ({split}.json.gz): PointNav episodes for\n"
      "view goals, ObjectNav episodes (goals_by_category with view points) for the semantic suite");
  cmd->add_option("TASKS", f->tasks, "tasks.json written by mjnav bench")->required();
  cmd->add_option("--data", f->data, "the dataset folder the tasks were made for")->required();
  cmd->add_option("--split", f->split, "the split the tasks were made for")->required();
  cmd->add_option("--format", f->format, "habitat")->check(CLI::IsMember({"habitat"}))->capture_default_str();
  cmd->add_option("--radius", f->radius, "goal radius, m")->check(FiniteRange(0.0, 100.0))->capture_default_str();
  cmd->add_option("--scene-dir", f->scene_dir,
                  "scene_id of scene NAME: SCENE_DIR/NAME.glb (write it with mjnav scenes export-mesh)")
      ->capture_default_str();
  cmd->add_option("--out", f->out, "output file, SPLIT.json.gz (gzip, as Habitat reads it), e.g. test.json.gz")->required();
  AddForceFlag(*cmd, f->force, "an existing file at --out");
  cmd->callback([f] { RunExportTasks(*f); });
}

}  // namespace mjnav::cli
