#pragma once
// A small rendered-like dataset for training tests: data/grid.h5 and split.json in a temp folder.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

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
    d.objects = {{1, "Couch", "couch"}, {2, "Table", "table"}};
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

}  // namespace mjnav::testing
