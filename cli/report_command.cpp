// mjnav report: one Markdown page from several mjnav bench folders.

#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "results/html_report.h"
#include "results/report.h"

namespace mjnav::cli {
namespace {

struct ReportFlags {
  std::vector<std::string> dirs;
  std::string out = "report.html";
  bool force = false;
};

void RunReport(const ReportFlags& f) {
  std::vector<std::filesystem::path> dirs(f.dirs.begin(), f.dirs.end());
  const std::string ext = std::filesystem::path(f.out).extension().string();
  MJNAV_CHECK(ext == ".html" || ext == ".htm" || ext == ".md",
              "--out " << f.out << ": writes HTML (.html) or Markdown (.md), not " << (ext.empty() ? "a file without an extension" : ext)
                       << "; for a PDF, open the .html in a browser and print it");
  CheckReplaceable(f.out);
  RefuseToReplace(f.out, "--out", f.force);
  const std::filesystem::path parent = std::filesystem::path(f.out).parent_path();
  const bool html = ext != ".md";
  const std::string page = html ? results::BuildHtmlReport(dirs) : results::BuildReport(dirs, f.out);
  OutputDir out(parent.empty() ? std::filesystem::path(".") : parent, "--out");
  WriteFileAtomic(f.out, page);
  out.Keep();
  std::printf("wrote %s (%zu results folders%s)\n", f.out.c_str(), dirs.size(),
              html ? ", one self-contained page" : "");
}

}  // namespace

void SetupReportCommand(CLI::App& app) {
  auto f = std::make_shared<ReportFlags>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Gather mjnav bench folders into one page in the paper's order: how each was run, its tables,\n"
      "curves and trajectory maps, the datasets and the training curves. HTML: one self-contained\n"
      "file (pictures inside, no network); Markdown (--out X.md): pictures linked relative to it");
  cmd->add_option("RESULTS_DIR", f->dirs, "folders written by mjnav bench")->required();
  cmd->add_option("--out", f->out, "the page to write: .html (self-contained) or .md")->capture_default_str();
  AddForceFlag(*cmd, f->force, "an existing page at --out");
  cmd->callback([f] { RunReport(*f); });
}

}  // namespace mjnav::cli
