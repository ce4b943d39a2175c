#include "dataset/thor_format.h"

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "dataset/h5_util.h"

namespace mjnav::dataset {

std::vector<int> ThorActions(const std::string& actions) {
  if (actions == "mjnav") return {kMoveForward, kMoveBack, kMoveLeft, kMoveRight, kRotateCcw, kRotateCw};
  MJNAV_CHECK(actions == "zhu", "--actions " << actions << ": must be mjnav or zhu");
  return {kMoveForward, kRotateCw, kRotateCcw, kMoveBack};
}

std::vector<int32_t> AllPairsSteps(const Dataset& data, const std::vector<int>& actions) {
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
      for (int a : actions) {
        int v = data.next[u][a];
        if (v < 0 || row[v] >= 0) continue;
        row[v] = row[u] + 1;
        queue[tail++] = v;
      }
    }
  }
  return steps;
}

void ExportThorH5(const Dataset& d, const std::filesystem::path& path, const ThorExportOptions& options) {
  MJNAV_CHECK(d.modalities.rgb && d.views.count == d.num_states(),
              d.scene << ": THOR-h5 needs RGB views ('observation'); render with rgb");
  const std::vector<int> actions = ThorActions(options.actions);
  const bool zhu = options.actions == "zhu";
  const hsize_t s = d.num_states();
  MJNAV_CHECK(options.features.empty() || (options.feature_dim > 0 && options.features.size() == s * options.feature_dim),
              d.scene << ": " << options.features.size() << " feature values for " << s << " states");
  StagingFile staging(path);  // removed after the writer is closed or abandoned
  h5::FileWriter writer(staging.path(), path.string());
  writer.Guard([&] {
    H5::H5File& f = writer.file();
    h5::WriteArray(f, "observation", {s, hsize_t(d.height), hsize_t(d.width), 3}, d.views.rgb.data(), 1);
    std::vector<double> location, rotation;
    for (const auto& p : d.position) location.insert(location.end(), {p.x(), p.y()});
    for (double h : d.heading_deg) rotation.push_back(zhu ? std::fmod(450.0 - h, 360.0) : h);
    h5::WriteArray(f, "location", {s, 2}, location.data());
    h5::WriteArray(f, "rotation", {s}, rotation.data());
    std::vector<int32_t> graph;
    for (const auto& t : d.next)
      for (int a : actions) graph.push_back(t[a]);
    h5::WriteArray(f, "graph", {s, hsize_t(actions.size())}, graph.data());
    std::vector<int32_t> steps = AllPairsSteps(d, actions);
    h5::WriteArray(f, "shortest_path_distance", {s, s}, steps.data(), 4);
    if (!options.features.empty())
      h5::WriteArray(f, "resnet_feature", {s, 1, hsize_t(options.feature_dim)}, options.features.data());
    h5::SetAttribute(f, "actions", std::string(zhu ? "MoveAhead,RotateRight,RotateLeft,MoveBack"
                                                   : "move_forward,move_back,move_left,move_right,rotate_ccw,rotate_cw"));
    h5::SetAttribute(f, "rotation_convention",
                     std::string(zhu ? "AI2-THOR: degrees clockwise from +z (mjnav's +y), location = (x, z)"
                                     : "mjnav: degrees counter-clockwise from +x"));
    h5::SetAttribute(f, "scene", d.scene);
    h5::SetAttribute(f, "scene_hash", d.scene_hash);
    h5::SetAttribute(f, "written_by", std::string("mjnav ") + MJNAV_VERSION);
  });
  writer.Close();
  staging.Commit();
}

}  // namespace mjnav::dataset
