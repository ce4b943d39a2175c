#include "dataset/thor_format.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "dataset/h5_util.h"

namespace mjnav::dataset {

std::vector<int32_t> AllPairsSteps(const Dataset& data) {
  const size_t s = size_t(data.num_states());
  std::vector<int32_t> steps(s * s, -1);
  std::vector<int> queue(s);
  for (size_t from = 0; from < s; ++from) {
    int32_t* row = &steps[from * s];
    size_t head = 0, tail = 0;
    row[from] = 0;
    queue[tail++] = int(from);
    while (head < tail) {
      int u = queue[head++];
      for (int v : data.next[u]) {
        if (v < 0 || row[v] >= 0) continue;
        row[v] = row[u] + 1;
        queue[tail++] = v;
      }
    }
  }
  return steps;
}

void ExportThorH5(const Dataset& d, const std::filesystem::path& path) {
  MJNAV_CHECK(d.modalities.rgb && d.views.count == d.num_states(),
              d.scene << ": THOR-h5 needs RGB views ('observation'); render with rgb");
  StagingFile staging(path);  // removed after the writer is closed or abandoned
  h5::FileWriter writer(staging.path(), path.string());
  writer.Guard([&] {
    H5::H5File& f = writer.file();
    const hsize_t s = d.num_states();
    h5::WriteArray(f, "observation", {s, hsize_t(d.height), hsize_t(d.width), 3}, d.views.rgb.data(), 1);
    std::vector<double> location;
    for (const auto& p : d.position) location.insert(location.end(), {p.x(), p.y()});
    h5::WriteArray(f, "location", {s, 2}, location.data());
    h5::WriteArray(f, "rotation", {s}, d.heading_deg.data());
    std::vector<int32_t> graph;
    for (const auto& t : d.next) graph.insert(graph.end(), t.begin(), t.end());
    h5::WriteArray(f, "graph", {s, hsize_t(kNumMoves)}, graph.data());
    std::vector<int32_t> steps = AllPairsSteps(d);
    h5::WriteArray(f, "shortest_path_distance", {s, s}, steps.data(), 4);
    h5::SetAttribute(f, "actions", std::string("move_forward,move_back,move_left,move_right,rotate_ccw,rotate_cw"));
    h5::SetAttribute(f, "scene", d.scene);
    h5::SetAttribute(f, "scene_hash", d.scene_hash);
    h5::SetAttribute(f, "written_by", std::string("mjnav ") + MJNAV_VERSION);
  });
  writer.Close();
  staging.Commit();
}

}  // namespace mjnav::dataset
