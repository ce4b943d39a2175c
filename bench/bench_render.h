#pragma once
// Rendering speed (mjnav bench-render): every state of a default house the naive way (MuJoCo's
// defaults, as its `record` sample does) and mjnav's tiled, culled, parallel way, in the same
// run; the same house in the flat style; a whole dataset file from scratch.

#include <algorithm>
#include <cstdint>
#include <string>
#include <thread>

namespace mjnav::bench {

struct BenchRenderOptions {
  int size = 64;        ///< image width and height in pixels
  uint64_t seed = 0;    ///< of the house
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));  ///< render threads for mjnav's renderer
  int naive_views = 256;  ///< views rendered the naive way (it is slow; the rate is what counts)
  std::string catalog = "sweethome3d";
};

void BenchRender(const BenchRenderOptions& options);

}  // namespace mjnav::bench
