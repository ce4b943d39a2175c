// mjnav scenes generate: its flags to scenes::GenerateScenes (scenes/generate_scenes.h).

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/validators.h"
#include "cli/grid_options.h"
#include "core/error.h"
#include "scenes/generate_scenes.h"
#include "scenes/scene_folder.h"

namespace mjnav::cli {
namespace {

struct GenerateFlags {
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

}  // namespace

void SetupScenesGenerateCommand(CLI::App& scenes) {
  auto opt = std::make_shared<GenerateFlags>();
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
  cmd->callback([opt] {
    scenes::GenerateScenesOptions o;
    o.out = opt->out;
    o.count = opt->count;
    o.seed = opt->seed;
    o.params.kind = opt->kind;
    ParseRooms(opt->rooms, o.params.min_rooms, o.params.max_rooms);
    o.params.grid = opt->grid.ToParams();
    o.params.triangle_budget = opt->triangle_budget;
    o.params.style = opt->style;
    o.catalog = opt->catalog;
    o.cache = !opt->no_cache;
    o.resume = opt->resume;
    o.force = opt->force;
    o.shard = opt->shard;
    scenes::GenerateScenes(o);
  });
}

}  // namespace mjnav::cli
