#pragma once
// Rendering scene folders into datasets (mjnav render): every grid view of each scene into
// OUT/<scene>.h5, one scene after another on one pool of GL contexts, a shard of the list when
// several machines split it, and --resume keeping the complete files of an interrupted run.

#include <algorithm>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace mjnav::renderer {

struct RenderScenesOptions {
  std::vector<std::string> scenes;  ///< scene folders, or folders of them
  std::string out;
  int size = 64;
  std::string modalities = "rgb,depth,semantic";
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  std::string shard;  ///< "I/N"; "": from a Slurm array, else every scene
  bool resume = false, force = false;
  int compression = 1;
  double lod = 0.5;  ///< RenderOptions::lod_pixels
};

/// The scene folders to render: each folder given, or, for a folder that is not one but holds
/// scene folders (what `scenes generate --out` wrote), every scene folder in it, by name.
std::vector<std::filesystem::path> SceneFoldersIn(const std::vector<std::string>& given);

/// Checks every scene and what it would replace before rendering any; fails naming the folder,
/// the file or the flag.
void RenderScenes(const RenderScenesOptions& options);

}  // namespace mjnav::renderer
