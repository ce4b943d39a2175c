// Rendering speed (bench/bench_render.h).

#include "bench/bench_render.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <thread>

#include <unistd.h>

#include "core/error.h"
#include "core/progress.h"
#include "core/rng.h"
#include "renderer/parallel_renderer.h"
#include "renderer/scene_dataset.h"
#include "scenes/catalog.h"
#include "scenes/model_library.h"
#include "scenes/mujoco_model.h"
#include "scenes/scene_folder.h"

namespace fs = std::filesystem;

namespace mjnav::bench {

void BenchRender(const BenchRenderOptions& f) {
  fs::path tmp = fs::temp_directory_path() / ("mjnav-bench-render-" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  auto catalog = scenes::OpenCatalog(f.catalog);
  scenes::ModelOptions models;
  models.cache_dir = scenes::DefaultCacheDir();
  // The default (realistic) house, and the same house in the flat style: what ceilings,
  // windows, textures and lamps cost.
  const uint64_t seed = ChildRng(f.seed, 0)();
  scenes::GeneratedScene house = scenes::GenerateSceneFolder({}, *catalog, models, seed, "house", tmp);
  scenes::GeneratorParams flat_params;
  flat_params.style = scenes::kStyleFlat;
  scenes::GeneratedScene flat_house =
      scenes::GenerateSceneFolder(flat_params, *catalog, models, seed, "flat", tmp);
  const fs::path scene_dir = tmp / "house";
  scenes::ModelPtr model = scenes::LoadMjcf(scene_dir / scenes::kSceneXml);
  scenes::ModelPtr flat_model = scenes::LoadMjcf(tmp / "flat" / scenes::kSceneXml);
  const int states = house.graph.num_states();
  std::printf("house: %d nodes, %d states, %d mesh faces, %d textures, %d lights; %dx%d rgb+depth+semantic\n",
              house.graph.num_nodes(), states, model->nmeshface, model->ntex, model->nlight, f.size,
              f.size);

  std::vector<renderer::CameraPose> poses;
  for (int s = 0; s < states; ++s) {
    Eigen::Vector2d p = house.graph.NodePosition(house.graph.NodeOf(s));
    poses.push_back({{p.x(), p.y(), house.graph.params().camera_height},
                     house.graph.HeadingDeg(house.graph.HeadingOf(s))});
  }
  const int naive_count = std::min(states, f.naive_views);
  std::vector<renderer::CameraPose> naive_poses(poses.begin(), poses.begin() + naive_count);

  // Each way renders on its own pool twice: the first pass pays for GL contexts and llvmpipe's
  // shader compilation (once per run), the second is what a run over many scenes sustains.
  auto time_it = [](const std::function<void()>& f) {
    auto t0 = std::chrono::steady_clock::now();
    f();
    return SecondsSince(t0);
  };
  const renderer::ViewSink discard = [](int, const dataset::Views&) {};

  // Naive: shadows and reflections on, exact meshes, no culling, one mjr_render +
  // mjr_readPixels per view and pass, one thread.
  renderer::RenderOptions naive = renderer::RenderOptions::Naive(f.size, f.size, {});
  naive.fov_deg = house.graph.params().fov_deg;
  renderer::RenderPool naive_pool(1);
  auto naive_run = [&] { naive_pool.Render(model.get(), naive, naive_poses, 1, discard); };
  double naive_cold = time_it(naive_run);
  double naive_warm = time_it(naive_run);
  std::printf("naive: %d views, first pass %.2f s (%.0f views/s), second %.2f s (%.0f views/s), 1 thread\n",
              naive_count, naive_cold, naive_count / naive_cold, naive_warm, naive_count / naive_warm);

  // Ours: tiles, culling (frustum, room portals, segmentation), render LOD, all jobs.
  renderer::RenderOptions ours;
  ours.width = ours.height = f.size;
  ours.fov_deg = house.graph.params().fov_deg;
  const renderer::RoomPortals portals(house.spec);
  renderer::RenderPool pool(f.jobs);
  auto ours_run = [&] { pool.Render(model.get(), ours, poses, ours.max_tiles, discard, &portals); };
  double ours_cold = time_it(ours_run);
  double ours_warm = time_it(ours_run);
  std::printf("ours:  %d views, first pass %.2f s (%.0f views/s), second %.2f s (%.0f views/s), %d jobs\n",
              states, ours_cold, states / ours_cold, ours_warm, states / ours_warm, f.jobs);

  // The same poses in the flat house (its lattice is the same points), on the same pool,
  // alternating with the realistic house; the best of five passes each, as the two differ
  // by less than this machine's run-to-run noise.
  const renderer::RoomPortals flat_portals(flat_house.spec);
  auto flat_run = [&] {
    pool.Render(flat_model.get(), ours, poses, ours.max_tiles, discard, &flat_portals);
  };
  time_it(flat_run);
  double flat_warm = time_it(flat_run);
  for (int pass = 0; pass < 4; ++pass) {
    ours_warm = std::min(ours_warm, time_it(ours_run));
    flat_warm = std::min(flat_warm, time_it(flat_run));
  }
  std::printf("flat:  the same %d views in --style flat; best of 5 passes: realistic %.0f views/s, flat %.0f views/s\n",
              states, states / ours_warm, states / flat_warm);

  // The whole house into a dataset file on a fresh pool: contexts, rendering, visibility,
  // compression and HDF5, as `mjnav render` does for one scene.
  renderer::SceneRenderSettings settings;
  settings.render = ours;
  double file_s = time_it([&] {
    renderer::RenderPool fresh(f.jobs);
    renderer::RenderSceneDataset(scene_dir, tmp / "house.h5", settings, fresh, nullptr);
  });
  std::printf("house dataset from scratch: %.2f s for %d states (target 5 s), %.1f MB\n", file_s,
              states, fs::file_size(tmp / "house.h5") / 1e6);
  fs::remove_all(tmp);
  double rate = states / ours_warm, naive_rate = naive_count / naive_warm;
  std::printf("first-pass ratio=%.1f (%.0f vs %.0f views/s)\n",
              (states / ours_cold) / (naive_count / naive_cold), states / ours_cold,
              naive_count / naive_cold);
  std::printf("views_per_s=%.0f naive_views_per_s=%.0f ratio=%.1f\n", rate, naive_rate,
              rate / naive_rate);
  std::printf("flat_views_per_s=%.0f realistic_vs_flat=%.2f (target >= 0.70)\n",
              states / flat_warm, flat_warm / ours_warm);
}

}  // namespace mjnav::bench
