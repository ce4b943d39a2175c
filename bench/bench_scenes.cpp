// Scene speed (bench/bench_scenes.h).

#include "bench/bench_scenes.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <unistd.h>

#include "core/error.h"
#include "core/progress.h"
#include "core/rng.h"
#include "scenes/catalog.h"
#include "scenes/model_library.h"
#include "scenes/mujoco_model.h"
#include "scenes/nav_grid.h"
#include "scenes/obstacle_field.h"
#include "scenes/ray_probe.h"
#include "scenes/scene_folder.h"

namespace fs = std::filesystem;

namespace mjnav::bench {

void BenchScenes(const BenchScenesOptions& opt) {
  auto catalog = scenes::OpenCatalog(opt.catalog);
  scenes::GeneratorParams params;
  scenes::ModelOptions models;
  models.cache_dir = scenes::DefaultCacheDir();
  fs::path tmp = fs::temp_directory_path() / ("mjnav-bench-scenes-" + std::to_string(::getpid()));
  fs::create_directories(tmp);

  // Warm the processed-model cache with the same houses, untimed.
  std::printf("warming the model cache with %d houses...\n", opt.houses);
  for (int k = 0; k < opt.houses; ++k)
    scenes::GenerateSceneFolder(params, *catalog, models, ChildRng(opt.seed, k)(), "warm", tmp);

  double total = 0, worst = 0, ours = 0, rays = 0;
  long long nodes = 0;
  for (int k = 0; k < opt.houses; ++k) {
    auto t0 = std::chrono::steady_clock::now();
    auto scene = scenes::GenerateSceneFolder(params, *catalog, models, ChildRng(opt.seed, k)(),
                                             "house", tmp);
    double t = SecondsSince(t0);
    total += t;
    worst = std::max(worst, t);
    nodes += scene.graph.num_nodes();

    // The grid alone, both ways, on the compiled model.
    scenes::ModelPtr model = scenes::LoadMjcf(tmp / "house" / scenes::kSceneXml);
    auto t1 = std::chrono::steady_clock::now();
    NavGraph graph = scenes::ComputeNavGraph(model.get(), params.grid, "house");
    ours += SecondsSince(t1);
    scenes::DataPtr data = scenes::MakeData(model.get());
    // The same lattice as the exact grid's: over the bounds of all geometry.
    const GridParams& g = params.grid;
    scenes::ObstacleField field(model.get(), data.get(), g.step_height, g.agent_height, g.cell,
                                g.agent_radius);
    scenes::LatticeFrame frame = scenes::LatticeOver(field.bounds(), g.cell);
    auto t2 = std::chrono::steady_clock::now();
    scenes::RayFanLattice(model.get(), data.get(), params.grid, frame.origin, frame.ni, frame.nj);
    rays += SecondsSince(t2);
    std::printf("house %d: %.3f s (%d attempts, %d nodes)\n", k, t, scene.attempts, graph.num_nodes());
  }
  fs::remove_all(tmp);
  std::printf("mean nodes per house: %.0f\n", static_cast<double>(nodes) / opt.houses);
  std::printf("grid: exact triangle clearance %.4f s/house, ray fans (32 dirs x 6 heights, nodes only) %.4f s/house\n",
              ours / opt.houses, rays / opt.houses);
  std::printf("house_s=%.3f worst_house_s=%.3f target_s=2 grid_s=%.4f rayfan_grid_s=%.4f ratio=%.1f\n",
              total / opt.houses, worst, ours / opt.houses, rays / opt.houses, rays / ours);
}

}  // namespace mjnav::bench
