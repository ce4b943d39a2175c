#pragma once
// A small rendered-like dataset for training tests: data/grid.h5 and split.json in a temp folder.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "agent/neonav/train.h"
#include "benchmark/split.h"
#include "core/nav_graph.h"
#include "dataset/dataset.h"
#include "dataset/native_format.h"

namespace mjnav::testing {

/// A 4 x 3 lattice with 4 headings; each view's depth image spells out its node and heading
/// in bands, so a small encoder can tell states apart. With `objects`, a Couch seen from state
/// 5 and a Table from state 30 (the split's target views), for label goals.
inline std::filesystem::path SyntheticViewData(const std::string& name, bool objects = true) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("mjnav_agent_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "data");
  std::vector<uint8_t> free(4 * 3, 1);
  GridParams grid;
  NavGraph graph = BuildLatticeGraph(grid, {0, 0}, 4, 3, free,
                                     [](const Eigen::Vector2d&, const Eigen::Vector2d&) { return true; });
  dataset::Dataset d;
  d.scene = "grid";
  d.scene_hash = "synthetic";
  d.width = d.height = 64;
  d.modalities = {false, true, false};
  dataset::FillStatesFromGraph(graph, d);
  d.has_view.assign(d.num_states(), 1);
  d.views = dataset::Views(d.num_states(), 64, 64, d.modalities);
  for (int s = 0; s < d.num_states(); ++s) {
    const auto& node = graph.nodes()[graph.NodeOf(s)];
    const float values[3] = {1.0f + 2.0f * node.i, 1.0f + 3.0f * node.j, 1.0f + 2.0f * graph.HeadingOf(s)};
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) d.views.depth[size_t(s) * 4096 + y * 64 + x] = values[std::min(2, y / 22)];
  }
  if (objects) {
    d.objects.resize(2);
    d.objects[0].id = 1;
    d.objects[0].category = d.objects[0].name = "Couch";
    d.objects[1].id = 2;
    d.objects[1].category = d.objects[1].name = "Table";
    d.visibility = {{5, 1, 0.2f, {0, 0, 63, 63}, 1.0f, true}, {30, 2, 0.2f, {0, 0, 63, 63}, 1.0f, true}};
  }
  dataset::WriteDatasetFile(dir / "data" / "grid.h5", d);
  benchmark::Split split;
  split.train = {"grid"};
  split.scene_hash = {{"grid", "synthetic"}};
  split.targets["grid"] = {{5, 0, "Table", d.name[5]}, {30, 0, "Sink", d.name[30]}};
  benchmark::WriteSplit(dir / "split.json", split);
  return dir;
}

/// NeoNav training options on SyntheticViewData(`dir`), into `dir`/`run`: Adam at 3e-3, batch 16,
/// stage 1 to 0.9 validation accuracy (at most 15 epochs), 40 stage-2 epochs, the paper's
/// target-only stop label (what the overfitting checks were sized for).
inline agent::TrainOptions SyntheticTrainOptions(const std::filesystem::path& dir, const std::string& run) {
  agent::TrainOptions o;
  o.data_dir = (dir / "data").string();
  o.split_file = (dir / "split.json").string();
  o.out_dir = (dir / run).string();
  o.model = agent::ModelConfig::Preset("cpu");
  o.optimizer = "adam";
  o.stage1_lr = 3e-3;
  o.stage2_lr = 3e-3;
  o.batch = 16;
  o.stage1_accuracy = 0.9;
  o.stage1_epochs = 15;
  o.stage2_epochs = 40;
  o.validation_fraction = 0.1;
  o.stop_label = "target";
  return o;
}

}  // namespace mjnav::testing
