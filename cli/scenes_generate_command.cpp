// mjnav scenes generate: furnished houses or single rooms as scene folders.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/validators.h"
#include "cli/grid_options.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/progress.h"
#include "core/rng.h"
#include "core/shard.h"
#include "scenes/catalog.h"
#include "scenes/model_library.h"
#include "scenes/scene_folder.h"

namespace mjnav::cli {
namespace {

struct GenerateOptions {
  std::string out;
  int count = 1;
  uint64_t seed = 0;
  std::string kind = "house";
  std::string rooms = "3:8";
  std::string catalog = "sweethome3d";
  std::string style = scenes::kStyleRealistic;
  GridFlags grid;
  int triangle_budget = 1500;
  bool no_cache = false;
  bool resume = false, force = false;
  std::string shard;  // "": from a Slurm array, else every scene
};

void ParseRooms(const std::string& text, int& lo, int& hi) {
  int a = 0, b = 0;
  char extra = 0;
  MJNAV_CHECK(std::sscanf(text.c_str(), "%d:%d%c", &a, &b, &extra) == 2,
              "--rooms " << text << ": expected MIN:MAX, e.g. 3:8");
  MJNAV_CHECK(3 <= a && a <= b && b <= 8, "--rooms " << text << ": need 3 <= MIN <= MAX <= 8");
  lo = a;
  hi = b;
}

/// Scene k's folder name: KIND_0007.
std::string SceneName(const std::string& kind, size_t k) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%04zu", kind.c_str(), k);
  return name;
}

void RunGenerate(const GenerateOptions& opt) {
  scenes::GeneratorParams params;
  params.kind = opt.kind;
  ParseRooms(opt.rooms, params.min_rooms, params.max_rooms);
  params.grid = opt.grid.ToParams();
  params.triangle_budget = opt.triangle_budget;
  params.style = opt.style;
  params.Validate();
  const Shard shard = ResolveShard(opt.shard, SlurmArrayEnvironment());
  const std::vector<size_t> mine = shard.Positions(size_t(opt.count));
  EnsureWritableDir(opt.out, "--out");
  // Before anything is generated: a scene folder this run would replace.
  if (!opt.resume)
    for (const size_t k : mine) RefuseToReplace(std::filesystem::path(opt.out) / SceneName(opt.kind, k), "--out", opt.force,
                                                "--resume to keep the complete scenes");
  auto catalog = scenes::OpenCatalog(opt.catalog);
  scenes::ModelOptions models;
  models.triangle_budget = opt.triangle_budget;
  if (!opt.no_cache) models.cache_dir = scenes::DefaultCacheDir();

  // Folders an interrupted run was still building: never complete, so start them again.
  if (opt.resume) RemoveStaleStaging(opt.out);
  if (!shard.Whole())
    std::printf("generating %zu of %d scenes (shard %s, from %s)\n", mine.size(), opt.count,
                shard.ToString().c_str(), shard.source.c_str());
  ProgressBar bar("generating " + opt.kind, int64_t(mine.size()), "scenes");
  // Scene k's seed and name depend on k alone, so the shards of a set give the set's bytes.
  for (size_t done = 0; done < mine.size(); ++done) {
    const size_t k = mine[done];
    SetInterruptNote(std::to_string(done) + " of " + std::to_string(mine.size()) + " scenes are complete in " + opt.out +
                     " (the one being built was removed); run the same command with --resume to generate the rest");
    const std::string name = SceneName(opt.kind, k);
    uint64_t scene_seed = ChildRng(opt.seed, static_cast<uint64_t>(k))();
    // Scene folders appear only when complete, so an existing one is done.
    if (opt.resume && std::filesystem::exists(std::filesystem::path(opt.out) / name / scenes::kSceneJson)) {
      bar.Add();
      std::fprintf(stdout, "%s/%s: already complete, skipped (--resume)\n", opt.out.c_str(), name.c_str());
      continue;
    }
    auto scene = scenes::GenerateSceneFolder(params, *catalog, models, scene_seed, name, opt.out);
    bar.Add();
    std::fprintf(stdout, "%s/%s: %zu rooms, %zu objects, %d navigable nodes, %d states\n",
                 opt.out.c_str(), name.c_str(), scene.spec.rooms.size(), scene.spec.objects.size(),
                 scene.graph.num_nodes(), scene.graph.num_states());
  }
  bar.Finish();
  SetInterruptNote("");
}

}  // namespace

void SetupScenesGenerateCommand(CLI::App& scenes) {
  auto opt = std::make_shared<GenerateOptions>();
  CLI::App* cmd = scenes.add_subcommand(
      "generate",
      "Generate furnished houses (or single rooms) as scene folders: scene.json, scene.xml with "
      "meshes/, navgraph.json and map.png");
  cmd->add_option("--out", opt->out, "folder that receives one sub-folder per scene")->required();
  cmd->add_option("--count", opt->count, "number of scenes")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", opt->seed, "seed for every random choice; same seed, same bytes")->check(SeedNumber())
      ->capture_default_str();
  cmd->add_option("--kind", opt->kind, "house (3-8 rooms), or one room: kitchen, living_room, bedroom, bathroom")
      ->check(CLI::IsMember({"house", "kitchen", "living_room", "bedroom", "bathroom"}))
      ->capture_default_str();
  cmd->add_option("--rooms", opt->rooms, "MIN:MAX rooms per house, within 3:8")->capture_default_str();
  cmd->add_option("--catalog", opt->catalog,
                  "sweethome3d, primitives, a .sh3f file, a folder of .sh3f files, or a mesh "
                  "folder with manifest.json")
      ->capture_default_str();
  cmd->add_option("--style", opt->style,
                  "realistic: ceilings, windows, textured floors and walls, a lamp per room; "
                  "flat: material colours, no ceilings or windows (the look before styles existed: the "
                  "same seed gives the same bytes as then)")
      ->check(CLI::IsMember({scenes::kStyleRealistic, scenes::kStyleFlat}))
      ->capture_default_str();
  AddGridFlags(*cmd, opt->grid);
  cmd->add_option("--triangle-budget", opt->triangle_budget,
                  "triangles per furniture model after simplification (meshoptimizer)")
      ->check(CLI::Range(12, 1000000))
      ->capture_default_str();
  cmd->add_flag("--no-cache", opt->no_cache,
                "do not read or write the processed-model cache ($MJNAV_CACHE_DIR or ~/.cache/mjnav)");
  cmd->add_flag("--resume", opt->resume,
                "keep scene folders that are already complete (an interrupted run leaves none "
                "half-written) and generate only the missing ones; the result is the same bytes");
  AddForceFlag(*cmd, opt->force, "scene folders of an earlier run in --out");
  cmd->add_option("--shard", opt->shard,
                  "I/N: generate only the scenes whose number is I modulo N (0-based), so N machines can "
                  "split a set into one --out; in a Slurm array job it defaults to the task's place in the "
                  "array (SLURM_ARRAY_TASK_ID), else 0/1");
  cmd->callback([opt] { RunGenerate(*opt); });
}

}  // namespace mjnav::cli
