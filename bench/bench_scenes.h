#pragma once
// Scene speed (mjnav bench-scenes): generating, compiling and gridding default houses with the
// model cache warm, and the exact grid against the brute-force ray-fan grid in the same run.

#include <cstdint>
#include <string>

namespace mjnav::bench {

struct BenchScenesOptions {
  int houses = 5;      ///< houses to time
  uint64_t seed = 0;   ///< of the houses
  std::string catalog = "sweethome3d";
};

void BenchScenes(const BenchScenesOptions& options);

}  // namespace mjnav::bench
