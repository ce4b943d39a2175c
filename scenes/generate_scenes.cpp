// Generating a set of scenes (scenes/generate_scenes.h).

#include "scenes/generate_scenes.h"

#include <cstdio>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/progress.h"
#include "core/rng.h"
#include "core/shard.h"
#include "scenes/catalog.h"
#include "scenes/model_library.h"
#include "scenes/scene_folder.h"

namespace mjnav::scenes {

namespace {

/// Scene k's folder name: KIND_0007.
std::string SceneName(const std::string& kind, size_t k) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%04zu", kind.c_str(), k);
  return name;
}

}  // namespace

void GenerateScenes(const GenerateScenesOptions& opt) {
  const GeneratorParams& params = opt.params;
  params.Validate();
  const Shard shard = ResolveShard(opt.shard, SlurmArrayEnvironment());
  const std::vector<size_t> mine = shard.Positions(size_t(opt.count));
  EnsureWritableDir(opt.out, "--out");
  // Before anything is generated: a scene folder this run would replace.
  if (!opt.resume)
    for (const size_t k : mine) RefuseToReplace(std::filesystem::path(opt.out) / SceneName(params.kind, k), "--out", opt.force,
                                                "--resume to keep the complete scenes");
  auto catalog = OpenCatalog(opt.catalog);
  ModelOptions models;
  models.triangle_budget = params.triangle_budget;
  if (opt.cache) models.cache_dir = DefaultCacheDir();

  // Folders an interrupted run was still building: never complete, so start them again.
  if (opt.resume) RemoveStaleStaging(opt.out);
  if (!shard.Whole())
    std::printf("generating %zu of %d scenes (shard %s, from %s)\n", mine.size(), opt.count,
                shard.ToString().c_str(), shard.source.c_str());
  ProgressBar bar("generating " + params.kind, int64_t(mine.size()), "scenes");
  // Scene k's seed and name depend on k alone, so the shards of a set give the set's bytes.
  for (size_t done = 0; done < mine.size(); ++done) {
    const size_t k = mine[done];
    SetInterruptNote(std::to_string(done) + " of " + std::to_string(mine.size()) + " scenes are complete in " + opt.out +
                     " (the one being built was removed); run the same command with --resume to generate the rest");
    const std::string name = SceneName(params.kind, k);
    uint64_t scene_seed = ChildRng(opt.seed, static_cast<uint64_t>(k))();
    // Scene folders appear only when complete, so an existing one is done.
    if (opt.resume && std::filesystem::exists(std::filesystem::path(opt.out) / name / kSceneJson)) {
      bar.Add();
      std::fprintf(stdout, "%s/%s: already complete, skipped (--resume)\n", opt.out.c_str(), name.c_str());
      continue;
    }
    auto scene = GenerateSceneFolder(params, *catalog, models, scene_seed, name, opt.out);
    bar.Add();
    std::fprintf(stdout, "%s/%s: %zu rooms, %zu objects, %d navigable nodes, %d states\n",
                 opt.out.c_str(), name.c_str(), scene.spec.rooms.size(), scene.spec.objects.size(),
                 scene.graph.num_nodes(), scene.graph.num_states());
  }
  bar.Finish();
  SetInterruptNote("");
}

}  // namespace mjnav::scenes
