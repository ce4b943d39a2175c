// Rendering scene folders into datasets (renderer/render_scenes.h).

#include "renderer/render_scenes.h"

#include <cstdio>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/progress.h"
#include "core/shard.h"
#include "dataset/native_format.h"
#include "renderer/scene_dataset.h"
#include "scenes/scene_folder.h"

namespace mjnav::renderer {

namespace fs = std::filesystem;

namespace {

/// A finished file from an earlier run must have been rendered with the same settings.
void CheckResumable(const fs::path& file, const fs::path& scene_dir, const RenderScenesOptions& f,
                    const dataset::Modalities& modalities) {
  dataset::DatasetReader existing(file);
  const dataset::Dataset& d = existing.meta();
  MJNAV_CHECK(d.width == f.size && d.height == f.size && d.modalities == modalities,
              file.string() << ": exists with size " << d.width << " and modalities "
                            << d.modalities.ToString() << ", but this run asks for --size "
                            << f.size << " --modalities " << modalities.ToString()
                            << "; remove it or use another --out");
  MJNAV_CHECK(d.scene_hash == scenes::SceneFolderHash(scene_dir),
              file.string() << ": was rendered from another version of " << scene_dir.string()
                            << " (scene_hash differs); remove it to render again");
}

}  // namespace

std::vector<fs::path> SceneFoldersIn(const std::vector<std::string>& given) {
  std::vector<fs::path> dirs;
  for (const auto& g : given) {
    fs::path dir = fs::path(g).lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();
    if (fs::is_directory(dir) && !fs::exists(dir / scenes::kSceneXml)) {
      std::vector<fs::path> inside;
      for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_directory() && fs::is_regular_file(entry.path() / scenes::kSceneXml)) inside.push_back(entry.path());
      std::sort(inside.begin(), inside.end());
      if (!inside.empty()) {
        dirs.insert(dirs.end(), inside.begin(), inside.end());
        continue;
      }
    }
    dirs.push_back(dir);
  }
  return dirs;
}

void RenderScenes(const RenderScenesOptions& f) {
  const Shard shard = ResolveShard(f.shard, SlurmArrayEnvironment());
  dataset::Modalities modalities = dataset::Modalities::Parse(f.modalities, "--modalities");
  SceneRenderSettings settings;
  settings.render.width = settings.render.height = f.size;
  settings.render.modalities = modalities;
  settings.render.lod_pixels = f.lod;
  settings.compression = f.compression;

  // Check every input before rendering anything.
  const std::vector<fs::path> scene_dirs = SceneFoldersIn(f.scenes);
  std::vector<fs::path> mine;
  std::set<std::string> names;
  for (size_t k = 0; k < scene_dirs.size(); ++k) {
    fs::path dir = scene_dirs[k];
    MJNAV_CHECK(fs::is_directory(dir), dir.string() << ": not a scene folder");
    MJNAV_CHECK(fs::is_regular_file(dir / scenes::kSceneXml),
                dir.string() << ": no " << scenes::kSceneXml << " (not a scene folder)");
    MJNAV_CHECK(names.insert(dir.filename().string()).second,
                dir.string() << ": two scenes named " << dir.filename().string()
                             << " would write the same file");
    // Writing into a scene folder would change its content hash, so the next --resume would
    // refuse its own file.
    MJNAV_CHECK(!IsSameOrInside(f.out, dir),
                "--out " << f.out << ": is inside the scene folder " << dir.string()
                         << "; write the datasets elsewhere");
    if (shard.Mine((long long)(k))) mine.push_back(dir);
  }
  // Before anything is rendered: a dataset this run would replace.
  if (!f.resume)
    for (const auto& dir : mine)
      RefuseToReplace(fs::path(f.out) / (dir.filename().string() + ".h5"), "--out", f.force,
                      "--resume to keep the complete datasets");
  std::vector<int> states;
  int64_t total = 0;
  for (const auto& dir : mine) {
    states.push_back(scenes::LoadSceneFolder(dir).graph.num_states());
    total += states.back();
  }
  OutputDir out(f.out, "--out");
  // Only files of runs that died: a render running beside this one keeps its own.
  if (f.resume) RemoveStaleStaging(f.out);
  const std::string shard_note = shard.ToString() + (shard.Whole() ? "" : ", from " + shard.source);
  std::printf("rendering %zu of %zu scenes (shard %s) at %dx%d, %s, %d jobs into %s\n",
              mine.size(), scene_dirs.size(), shard_note.c_str(), f.size, f.size,
              modalities.ToString().c_str(), f.jobs, f.out.c_str());
  std::fflush(stdout);
  RenderPool pool(f.jobs);
  ProgressBar bar("rendering", total, "views");
  int64_t before = 0;
  std::vector<std::string> skipped;
  for (size_t k = 0; k < mine.size(); ++k) {
    SetInterruptNote(std::to_string(k) + " of " + std::to_string(mine.size()) + " datasets are complete in " + f.out +
                     " (this run's partial files were removed); run the same command with --resume to render the rest");
    fs::path file = fs::path(f.out) / (mine[k].filename().string() + ".h5");
    if (f.resume && fs::exists(file)) {
      CheckResumable(file, mine[k], f, modalities);
      skipped.push_back(file.filename().string());
      before += states[k];
      bar.Update(before);
      continue;
    }
    RenderSceneDataset(mine[k], file, settings, pool,
                                 [&](int done) { bar.Update(before + done); });
    before += states[k];
  }
  bar.Finish();
  SetInterruptNote("");
  out.Keep();
  if (!skipped.empty()) {
    std::string names;
    for (const auto& n : skipped) names += (names.empty() ? "" : ", ") + n;
    std::printf("--resume: %zu datasets were already complete and are kept as they are: %s\n",
                skipped.size(), names.c_str());
  }
  std::printf("wrote %zu datasets into %s\n", mine.size() - skipped.size(), f.out.c_str());
}

}  // namespace mjnav::renderer
