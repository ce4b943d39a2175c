// mjnav report: one Markdown page from several mjnav bench folders.

#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "core/atomic_file.h"
#include "results/report.h"

namespace mjnav::cli {
namespace {

struct ReportFlags {
  std::vector<std::string> dirs;
  std::string out = "report.md";
};

void RunReport(const ReportFlags& f) {
  std::vector<std::filesystem::path> dirs(f.dirs.begin(), f.dirs.end());
  const std::filesystem::path parent = std::filesystem::path(f.out).parent_path();
  const std::string page = results::BuildReport(dirs, f.out);
  OutputDir out(parent.empty() ? std::filesystem::path(".") : parent, "--out");
  WriteFileAtomic(f.out, page);
  out.Keep();
  std::printf("wrote %s (%zu results folders)\n", f.out.c_str(), dirs.size());
}

}  // namespace

void SetupReportCommand(CLI::App& app) {
  auto f = std::make_shared<ReportFlags>();
  CLI::App* cmd = app.add_subcommand("report", "Gather the tables, curves and trajectory maps of mjnav bench folders into one Markdown page");
  cmd->add_option("RESULTS_DIR", f->dirs, "folders written by mjnav bench")->required();
  cmd->add_option("--out", f->out, "the page to write; pictures are linked relative to it")->capture_default_str();
  cmd->callback([f] { RunReport(*f); });
}

}  // namespace mjnav::cli
