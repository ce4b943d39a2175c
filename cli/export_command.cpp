// mjnav export: datasets in the layouts other tools read (AVD, THOR-h5).

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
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
};

/// The dataset files of DATA: the file itself, or every .h5 in the folder, by name.
std::vector<fs::path> DatasetFiles(const std::string& data) {
  if (fs::is_regular_file(data)) return {data};
  MJNAV_CHECK(fs::is_directory(data), data << ": no such dataset file or folder");
  std::vector<fs::path> files;
  for (const auto& [scene, file] : dataset::ListDatasetFiles(data)) files.push_back(file);
  return files;
}

void RunExport(const ExportFlags& f) {
  std::vector<fs::path> files = DatasetFiles(f.data);
  // Read every header first: a foreign or truncated file fails before anything is written.
  for (const auto& file : files) dataset::DatasetReader check(file);
  EnsureWritableDir(f.out, "--out");
  ProgressBar bar("exporting " + f.format, int64_t(files.size()), "scenes");
  for (size_t k = 0; k < files.size(); ++k) {
    dataset::Dataset d = dataset::ReadDataset(files[k]);
    const std::string what = files[k].string() + ": attribute 'scene'";
    if (f.format == "avd") dataset::ExportAvd(d, int(k) + 1, JoinFileName(f.out, d.scene, what));
    else dataset::ExportThorH5(d, JoinFileName(f.out, d.scene + ".h5", what));
    bar.Add();
  }
  bar.Finish();
  std::printf("exported %zu scenes as %s into %s\n", files.size(), f.format.c_str(), f.out.c_str());
}

}  // namespace

void SetupExportCommand(CLI::App& app) {
  auto f = std::make_shared<ExportFlags>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write datasets in other tools' layouts: avd (Active Vision Dataset folders: JPEG, uint16\n"
      "depth PNG, annotations.json, image_structs.mat) or thor-h5 (Zhu et al.'s scene dumps)");
  cmd->add_option("DATA", f->data, "a dataset file (.h5) or a folder of them")->required();
  cmd->add_option("--format", f->format, "avd or thor-h5")
      ->required()
      ->check(CLI::IsMember({"avd", "thor-h5"}));
  cmd->add_option("--out", f->out, "output folder (one scan folder or .h5 per scene)")->required();
  cmd->callback([f] { RunExport(*f); });
}

}  // namespace mjnav::cli
