// mjnav dataset info | show: what a dataset file holds, and a contact sheet of one node.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "cli/commands.h"
#include "core/error.h"
#include "core/json_io.h"
#include "dataset/contact_sheet.h"
#include "dataset/native_format.h"
#include "scenes/scene_folder.h"

namespace mjnav::cli {
namespace {

namespace fs = std::filesystem;

struct InfoFlags {
  std::string file;
  bool json = false;
};

/// The share of depth pixels with no return (0: nothing within the far plane, e.g. above walls
/// without a ceiling) over the states with views; -1 without depth.
double NoReturnFraction(const dataset::DatasetReader& reader) {
  const dataset::Dataset& d = reader.meta();
  if (!d.modalities.depth || d.width == 0) return -1;
  int64_t none = 0, pixels = 0;
  constexpr int kSlice = 256;
  for (int begin = 0; begin < d.num_states(); begin += kSlice) {
    const int count = std::min(kSlice, d.num_states() - begin);
    const dataset::Views v = reader.ReadViews(begin, count);
    const size_t n = size_t(d.width) * d.height;
    for (int i = 0; i < count; ++i) {
      if (!d.has_view[size_t(begin + i)]) continue;
      for (size_t p = 0; p < n; ++p) none += v.depth[size_t(i) * n + p] == 0.0f;
      pixels += int64_t(n);
    }
  }
  return pixels == 0 ? -1 : double(none) / double(pixels);
}

/// A folder given where a dataset file is asked for: say which folder it is and what to pass.
void CheckNotAFolder(const std::string& file) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(file)) return;
  MJNAV_CHECK(!fs::is_regular_file(fs::path(file) / scenes::kSceneXml),
              file << ": is a scene folder, not a dataset; render it (mjnav render " << file
                   << " --out DATA) and pass DATA/" << fs::path(file).lexically_normal().filename().string() << ".h5");
  std::string first;
  for (const auto& entry : fs::directory_iterator(file))
    if (entry.path().extension() == ".h5" && (first.empty() || entry.path().string() < first)) first = entry.path().string();
  MJNAV_CHECK(first.empty(), file << ": is a folder of datasets; pass one of its .h5 files, e.g. " << first);
  MJNAV_FAIL(file << ": is a folder, not a dataset file (.h5)");
}

void RunInfo(const InfoFlags& f) {
  CheckNotAFolder(f.file);
  dataset::DatasetReader reader(f.file);
  const dataset::Dataset& d = reader.meta();
  std::map<int, std::string> category_of = d.ObjectCategories();
  std::map<std::string, int> objects, candidates;
  for (const auto& o : d.objects) ++objects[o.category];
  int views_with = 0;
  for (uint8_t v : d.has_view) views_with += v;
  for (const auto& r : d.visibility)
    if (r.target_candidate) ++candidates[category_of[r.object]];
  const auto bytes = fs::file_size(f.file);
  const double no_return = NoReturnFraction(reader);
  if (f.json) {
    Json j;
    j["file"] = f.file;
    j["scene"] = d.scene;
    j["scene_hash"] = d.scene_hash;
    j["source"] = d.source;
    j["software_version"] = d.software_version;
    j["states"] = d.num_states();
    j["nodes"] = d.num_nodes();
    j["views_per_node"] = d.grid.views;
    j["states_with_views"] = views_with;
    j["width"] = d.width;
    j["height"] = d.height;
    j["modalities"] = d.modalities.ToString();
    j["grid"] = d.grid.ToJson();
    j["objects_per_category"] = objects;
    j["target_candidates_per_category"] = candidates;
    j["visibility_records"] = d.visibility.size();
    if (no_return >= 0) j["depth_no_return_fraction"] = no_return;
    j["bytes"] = bytes;
    std::printf("%s\n", j.dump(1).c_str());
    return;
  }
  std::printf("file        %s (%.1f MB)\n", f.file.c_str(), bytes / 1e6);
  std::printf("scene       %s (%s, hash %s, mjnav %s)\n", d.scene.c_str(), d.source.c_str(),
              d.scene_hash.c_str(), d.software_version.c_str());
  std::printf("states      %d (%d nodes x %d views), %d with images\n", d.num_states(),
              d.num_nodes(), d.grid.views, views_with);
  std::printf("grid        cell %.2f m, camera %.2f m, fov %.0f deg\n", d.grid.cell,
              d.grid.camera_height, d.grid.fov_deg);
  std::printf("images      %dx%d %s\n", d.width, d.height,
              d.modalities.ToString().empty() ? "(none)" : d.modalities.ToString().c_str());
  if (no_return >= 0)
    std::printf("depth       no return in %.1f%% of the pixels (nothing within the far plane)\n", 100 * no_return);
  std::printf("visibility  %zu records; target rule: >= %.0f%% of the image, <= %.1f m\n",
              d.visibility.size(), 100 * d.target_rule.min_fraction, d.target_rule.max_distance);
  std::printf("objects     %zu\n", d.objects.size());
  std::printf("  %-13s %7s %17s\n", "category", "objects", "target candidates");
  for (const auto& [category, n] : objects)
    std::printf("  %-13s %7d %17d\n", category.empty() ? "(none)" : category.c_str(), n,
                candidates.count(category) ? candidates[category] : 0);
}

struct ShowFlags {
  std::string file;
  int state = 0;
  std::string out;
};

void RunShow(const ShowFlags& f) {
  CheckNotAFolder(f.file);
  dataset::DatasetReader reader(f.file);
  const dataset::Dataset& d = reader.meta();
  MJNAV_CHECK(f.state >= 0 && f.state < d.num_states(),
              "--state " << f.state << ": out of range (" << f.file << " has " << d.num_states()
                         << " states)");
  MJNAV_CHECK(d.width > 0, f.file << ": holds no views (graph only); nothing to show");
  // The views at the state's node in heading order (0, 90, 180, 270 degrees for K = 4),
  // whichever of them was asked for, so sheets of different nodes line up.
  std::vector<int> states;
  for (int s = 0; s < d.num_states(); ++s)
    if (d.node[s] == d.node[f.state]) states.push_back(s);
  std::stable_sort(states.begin(), states.end(),
                   [&](int a, int b) { return d.heading_deg[a] < d.heading_deg[b]; });
  dataset::Views views(int(states.size()), d.width, d.height, d.modalities);
  for (size_t c = 0; c < states.size(); ++c) {
    MJNAV_CHECK(d.has_view[states[c]], f.file << ": state " << states[c] << " has no view");
    dataset::Views one = reader.ReadViews(states[c], 1);
    const size_t n = size_t(d.width) * d.height;
    if (!one.rgb.empty()) std::copy(one.rgb.begin(), one.rgb.end(), views.rgb.begin() + 3 * n * c);
    if (!one.depth.empty()) std::copy(one.depth.begin(), one.depth.end(), views.depth.begin() + n * c);
    if (!one.semantic.empty())
      std::copy(one.semantic.begin(), one.semantic.end(), views.semantic.begin() + n * c);
  }
  dataset::DrawContactSheet(d, views, states).WritePng(f.out);
  std::printf("wrote %s: %zu views at node %d\n", f.out.c_str(), states.size(), d.node[f.state]);
}

}  // namespace

void SetupDatasetCommand(CLI::App& app) {
  CLI::App* dataset = app.add_subcommand("dataset", "Inspect rendered or imported datasets");
  dataset->require_subcommand(1);

  auto info = std::make_shared<InfoFlags>();
  CLI::App* i = dataset->add_subcommand(
      "info", "Scene, states, images, the share of depth pixels with no return, objects and target-view\n"
      "candidates per category of a dataset");
  i->add_option("FILE", info->file, "a dataset file (.h5) written by render or import-avd")
      ->required();
  i->add_flag("--json", info->json, "print JSON instead of a table");
  i->callback([info] { RunInfo(*info); });

  auto show = std::make_shared<ShowFlags>();
  CLI::App* s = dataset->add_subcommand(
      "show", "Contact sheet of the K views at one node: RGB, depth as a colour map, segmentation");
  s->add_option("FILE", show->file, "a dataset file (.h5)")->required();
  s->add_option("--state", show->state, "a state at the node to show; the sheet has the node's views in heading order (0, 90, 180, 270 "
                  "degrees for K = 4)")
      ->capture_default_str();
  s->add_option("--out", show->out, "PNG file to write")->required();
  s->callback([show] { RunShow(*show); });
}

}  // namespace mjnav::cli
