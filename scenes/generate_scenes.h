#pragma once
// Generating a set of scenes (mjnav scenes generate): furnished houses or single rooms as scene
// folders OUT/KIND_NNNN, scene k seeded by (seed, k) alone, so shards of a set and a --resume of an
// interrupted run give the same bytes as one straight run.

#include <cstdint>
#include <string>

#include "scenes/house_generator.h"

namespace mjnav::scenes {

struct GenerateScenesOptions {
  std::string out;   ///< folder of the scene folders
  int count = 1;
  uint64_t seed = 0;
  GeneratorParams params;  ///< kind, rooms, grid, triangle budget, style
  std::string catalog = "sweethome3d";
  bool cache = true;  ///< read and write the processed-model cache
  bool resume = false, force = false;
  std::string shard;  ///< "I/N"; "": from a Slurm array, else every scene
};

/// Checks the parameters and what it would replace before generating any scene.
void GenerateScenes(const GenerateScenesOptions& options);

}  // namespace mjnav::scenes
