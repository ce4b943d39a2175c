// mjnav export: datasets in the layouts other tools read (AVD, THOR-h5).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <regex>

#include "agent/neonav/view_features.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/path_name.h"
#include "core/progress.h"
#include "dataset/avd_format.h"
#include "dataset/dataset_folder.h"
#include "dataset/native_format.h"
#include "dataset/thor_format.h"

namespace mjnav::cli {
namespace {

namespace fs = std::filesystem;

struct ExportFlags {
  std::string data;
  std::string format;
  std::string out;
  std::string actions = "mjnav";
  std::string encoder;
  bool force = false;
};

/// The dataset files of DATA: the file itself, or every .h5 in the folder, by name.
std::vector<fs::path> DatasetFiles(const std::string& data) {
  if (fs::is_regular_file(data)) return {data};
  MJNAV_CHECK(fs::is_directory(data), data << ": no such dataset file or folder");
  std::vector<fs::path> files;
  for (const auto& [scene, file] : dataset::ListDatasetFiles(data)) files.push_back(file);
  return files;
}

/// One instance_id_map.txt serves every scan of an AVD root: scans of another export in --out
/// would be renumbered (or overwritten: names follow the scenes' order), so they are refused.
void RefuseOtherScans(const std::string& out, const std::vector<dataset::Dataset>& meta) {
  if (!fs::is_directory(out)) return;
  const std::regex scan_name("Home_[0-9]{3}_[0-9]");
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || !std::regex_match(name, scan_name)) continue;
    std::string scene = "?";
    const fs::path sidecar = entry.path() / "mjnav_scan.json";
    if (fs::is_regular_file(sidecar)) {
      Json j = ReadJsonFile(sidecar);
      if (j.is_object() && j.contains("scene") && j["scene"].is_string()) scene = j["scene"].get<std::string>();
    }
    const int home = std::stoi(name.substr(5, 3));
    const bool same = home >= 1 && home <= int(meta.size()) && meta[size_t(home - 1)].scene == scene &&
                      name == dataset::AvdScanName(home, 1);
    MJNAV_CHECK(same, "--out " << out << ": holds " << name << " (scene " << scene << ") of another export; AVD "
                               << "numbers the scans of a root together: export all scenes at once, or into another folder");
  }
}

void RunExport(const ExportFlags& f) {
  std::vector<fs::path> files = DatasetFiles(f.data);
  // Read every header first: a foreign or truncated file fails before anything is written.
  std::vector<dataset::Dataset> meta;
  for (const auto& file : files) meta.push_back(dataset::DatasetReader(file).meta());
  MJNAV_CHECK(f.format == "thor-h5" || (f.actions == "mjnav" && f.encoder.empty()),
              "--actions and --encoder: for --format thor-h5 only");
  std::unique_ptr<dataset::AvdInstances> instances;
  if (f.format == "avd") {
    MJNAV_CHECK(files.size() <= 999, f.data << ": " << files.size() << " scenes; AVD names number homes 1..999");
    std::vector<const dataset::Dataset*> all;
    for (const auto& m : meta) all.push_back(&m);
    instances = std::make_unique<dataset::AvdInstances>(all);
    RefuseOtherScans(f.out, meta);  // another export's scans, even with --force
  }
  RefuseToReplace(f.out, "--out", f.force);
  EnsureWritableDir(f.out, "--out");
  ProgressBar bar("exporting " + f.format, int64_t(files.size()), "scenes");
  std::string listing;
  for (size_t k = 0; k < files.size(); ++k) {
    dataset::Dataset d = dataset::ReadDataset(files[k]);
    if (f.format == "avd") {
      // AVD's loaders take the home and scan from the folder's and images' names.
      const std::string scan = dataset::AvdScanName(int(k) + 1, 1);
      dataset::ExportAvd(d, int(k) + 1, *instances, fs::path(f.out) / scan);
      listing += "  " + d.scene + " -> " + (fs::path(f.out) / scan).string() + "\n";
    } else {
      dataset::ThorExportOptions thor;
      thor.actions = f.actions;
      if (!f.encoder.empty()) {
        agent::ViewFeatures features = agent::EncodeViews(f.encoder, d, files[k].string());
        thor.feature_dim = features.dim;
        thor.features = std::move(features.values);
      }
      dataset::ExportThorH5(d, JoinFileName(f.out, d.scene + ".h5", files[k].string() + ": attribute 'scene'"), thor);
    }
    bar.Add();
  }
  // AVD keeps one instance list for all its scans, at the root.
  if (instances) WriteFileAtomic(fs::path(f.out) / "instance_id_map.txt", instances->IdMapText());
  bar.Finish();
  std::printf("exported %zu scenes as %s into %s\n%s", files.size(), f.format.c_str(), f.out.c_str(), listing.c_str());
}

}  // namespace

void SetupExportCommand(CLI::App& app) {
  auto f = std::make_shared<ExportFlags>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write datasets in other tools' layouts: avd (Active Vision Dataset scans Home_001_1, ...:\n"
      "JPEG, uint16 depth PNG, annotations.json, image_structs.mat, cameras.txt, instance names;\n"
      "one instance_id_map.txt at the root) or thor-h5 (Zhu et al.'s scene dumps)");
  cmd->add_option("DATA", f->data, "a dataset file (.h5) or a folder of them")->required();
  cmd->add_option("--format", f->format, "avd or thor-h5")
      ->required()
      ->check(CLI::IsMember({"avd", "thor-h5"}));
  cmd->add_option("--out", f->out, "output folder (one scan folder or .h5 per scene; refused when it holds anything, unless --force)")->required();
  AddForceFlag(*cmd, f->force, "an earlier export in --out");
  cmd->add_option("--actions", f->actions,
                  "thor-h5: mjnav (our six motion actions, our headings) or zhu (Zhu et al.'s MoveAhead,\n"
                  "RotateRight, RotateLeft, MoveBack and AI2-THOR's rotation, for their scene loader)")
      ->check(CLI::IsMember({"mjnav", "zhu"}))
      ->capture_default_str();
  cmd->add_option("--encoder", f->encoder,
                  "thor-h5: a trained run (mjnav train) whose encoder writes resnet_feature (states x 1 x D);\n"
                  "without it the file has no resnet_feature")
      ->check(CLI::ExistingDirectory);
  cmd->callback([f] { RunExport(*f); });
}

}  // namespace mjnav::cli
