// mjnav scenes import-avd: real Active Vision Dataset scans as navigation datasets.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "core/atomic_file.h"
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
};

void RunImportAvd(const ImportAvdFlags& f) {
  OutputDir out(f.out, "--out");
  ProgressBar bar("importing AVD scans", int64_t(f.scans.size()), "scans");
  for (const auto& scan : f.scans) {
    dataset::Dataset d = dataset::ImportAvd(scan, f.size);
    fs::path file = JoinFileName(f.out, d.scene + ".h5", scan + ": scan name");
    dataset::WriteDatasetFile(file, d);
    bar.Add();
    int with = 0;
    for (uint8_t v : d.has_view) with += v;
    std::printf("%s: %d images at %d nodes, %d with views, %zu boxes -> %s\n", scan.c_str(),
                d.num_states(), d.num_nodes(), with, d.visibility.size(), file.c_str());
  }
  bar.Finish();
  out.Keep();
}

}  // namespace

void SetupScenesImportAvdCommand(CLI::App& scenes) {
  auto f = std::make_shared<ImportAvdFlags>();
  CLI::App* cmd = scenes.add_subcommand(
      "import-avd",
      "Import Active Vision Dataset scans (annotations.json + image_structs.mat, images optional)\n"
      "as datasets: graph, positions, headings, boxes, and views where images exist");
  cmd->add_option("SCAN_DIR", f->scans, "AVD scan folders")->required();
  cmd->add_option("--out", f->out, "output folder for the datasets (one .h5 per scan)")->required();
  cmd->add_option("--size", f->size, "width the images are resized to (height keeps the aspect)")
      ->check(CLI::Range(16, 512))
      ->capture_default_str();
  cmd->callback([f] { RunImportAvd(*f); });
}

}  // namespace mjnav::cli
