// mjnav scenes import-avd: real Active Vision Dataset scans as navigation datasets.

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "cli/commands.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/json_io.h"
#include "core/path_name.h"
#include "core/progress.h"
#include "dataset/avd_format.h"
#include "dataset/native_format.h"

namespace mjnav::cli {
namespace {

namespace fs = std::filesystem;

struct ImportAvdFlags {
  std::vector<std::string> scans;
  std::string out;
  int size = 64;
  bool square = false, force = false;
  std::string targets;
};

std::string ScanName(const fs::path& scan) {
  return scan.filename().empty() ? scan.parent_path().filename().string() : scan.filename().string();
}

/// Target images one category of a scan may list (an AVD scan has a few thousand images).
constexpr size_t kMaxTargetImages = 100000;

/// --targets: {"SCAN": {"CATEGORY": ["IMAGE.jpg", ...]}}; every scan named must be imported.
std::map<std::string, std::map<std::string, std::vector<std::string>>> ReadTargetImages(
    const std::string& file, const std::vector<std::string>& scans) {
  std::map<std::string, std::map<std::string, std::vector<std::string>>> out;
  if (file.empty()) return out;
  Json j = ReadJsonFile(file);
  JsonField root(j, file);
  if (!j.is_object()) root.Fail("expected {\"SCAN\": {\"CATEGORY\": [\"IMAGE.jpg\", ...]}}");
  std::set<std::string> known;
  for (const auto& s : scans) known.insert(ScanName(s));
  for (auto scan = j.begin(); scan != j.end(); ++scan) {
    JsonField categories = root[scan.key()];
    if (!known.count(scan.key())) categories.Fail("not a scan of this import");
    if (!scan.value().is_object()) categories.Fail("expected {\"CATEGORY\": [\"IMAGE.jpg\", ...]}");
    for (auto c = scan.value().begin(); c != scan.value().end(); ++c) {
      JsonField list = categories[c.key()];
      if (c.key().empty()) list.Fail("empty category name");
      if (list.Size() == 0) list.Fail("no images");
      if (list.Size() > kMaxTargetImages) list.Fail("more than " + std::to_string(kMaxTargetImages) + " images");
      for (size_t i = 0; i < list.Size(); ++i) out[scan.key()][c.key()].push_back(list[i].String());
    }
  }
  return out;
}

void RunImportAvd(const ImportAvdFlags& f) {
  auto targets = ReadTargetImages(f.targets, f.scans);
  for (const auto& scan : f.scans) RefuseToReplace(fs::path(f.out) / (ScanName(scan) + ".h5"), "--out", f.force);
  OutputDir out(f.out, "--out");
  ProgressBar bar("importing AVD scans", int64_t(f.scans.size()), "scans");
  for (const auto& scan : f.scans) {
    dataset::AvdImportOptions options;
    options.width = f.size;
    options.square = f.square;
    options.target_images = targets[ScanName(scan)];
    options.target_images_file = f.targets;
    dataset::Dataset d = dataset::ImportAvd(scan, options);
    fs::path file = JoinFileName(f.out, d.scene + ".h5", scan + ": scan name");
    dataset::WriteDatasetFile(file, d);
    bar.Add();
    int with = 0;
    for (uint8_t v : d.has_view) with += v;
    std::string views = with == 0 ? "no images (no jpg_rgb/ or high_res_depth/): graph, poses and boxes only"
                                  : std::to_string(with) + " of " + std::to_string(d.num_states()) + " images with views (" +
                                        d.modalities.ToString() + ", " + std::to_string(d.width) + "x" +
                                        std::to_string(d.height) + ")";
    std::printf("%s: %d images at %d locations (%d views each), %zu boxes, %zu objects; %s -> %s\n", scan.c_str(),
                d.num_states(), d.num_nodes(), d.grid.views, d.visibility.size(), d.objects.size(), views.c_str(),
                file.c_str());
  }
  bar.Finish();
  out.Keep();
}

}  // namespace

void SetupScenesImportAvdCommand(CLI::App& scenes) {
  auto f = std::make_shared<ImportAvdFlags>();
  CLI::App* cmd = scenes.add_subcommand(
      "import-avd",
      "Import Active Vision Dataset scans (annotations.json + image_structs.mat; jpg_rgb/ and\n"
      "high_res_depth/ optional, but complete where present) as datasets: graph, positions,\n"
      "headings, boxes, instances (present_instance_names.txt, the root's instance_id_map.txt)");
  cmd->add_option("SCAN_DIR", f->scans, "AVD scan folders (Home_011_1, ...)")->required();
  cmd->add_option("--out", f->out, "output folder for the datasets (one .h5 per scan)")->required();
  AddForceFlag(*cmd, f->force, "datasets of an earlier import in --out");
  cmd->add_option("--size", f->size, "width the images are resized to (height keeps the aspect)")
      ->check(CLI::Range(16, 512))
      ->capture_default_str();
  cmd->add_flag("--square", f->square,
                "resize to SIZE x SIZE, as the NeoNav authors' code does (NeoNav models take square images)");
  cmd->add_option("--targets", f->targets,
                  "JSON {\"SCAN\": {\"CATEGORY\": [\"IMAGE.jpg\", ...]}}: target images per category "
                  "(e.g. the authors' test tasks), made target-view candidates of that category");
  cmd->callback([f] { RunImportAvd(*f); });
}

}  // namespace mjnav::cli
