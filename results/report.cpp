#include "results/report.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/text_sinks.h"
#include "results/html_report.h"

namespace mjnav::results {

namespace fs = std::filesystem;

namespace {

std::string ReadText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  MJNAV_CHECK(in, file.string() << ": cannot be read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `file` as a link from the page's folder (forward slashes).
std::string Link(const fs::path& file, const fs::path& page) {
  fs::path base = fs::absolute(page).parent_path();
  return fs::relative(fs::absolute(file), base).generic_string();
}

/// The folder's own name, also when given with a trailing slash.
std::string FolderName(const fs::path& dir) {
  fs::path p = dir.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

}  // namespace

std::string BuildReport(const std::vector<fs::path>& given, const fs::path& page) {
  MJNAV_CHECK(!given.empty(), "report: give at least one results folder");
  // The paper's order: cross-target, cross-scene (stop on, then off), reversed, semantic.
  std::vector<std::pair<int, fs::path>> ordered;
  for (const auto& dir : given) ordered.push_back({PaperOrderOf(dir), dir});
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<fs::path> dirs;
  for (const auto& [order, dir] : ordered) dirs.push_back(dir);
  std::string md = "# mjnav benchmark report\n\n";
  md += "Each section is one `mjnav bench` run, in the paper's order: its tables (success rate / SPL in actions, the paper's definition, both in %; then metric SPL, Habitat's), the success curves and a few "
        "trajectory maps. Every episode is in the folder's results.json; the tasks are in its tasks.json "
        "(`mjnav bench --tasks` runs them again).\n\n";
  for (const auto& dir : dirs) {
    const fs::path table = dir / "table.md";
    MJNAV_CHECK(fs::exists(table), dir.string() << ": no table.md (not a folder written by mjnav bench)");
    // Folder names are the user's: escaped as Markdown text, percent-encoded as link targets.
    md += "## " + MarkdownText(FolderName(dir)) + "\n\n";
    md += "Folder: [" + MarkdownText(Link(dir, page)) + "](" + UrlPath(Link(dir, page)) + ")\n\n";
    md += ReadText(table) + "\n";
    for (const auto& [file, what] : {std::pair{"curve_steps.svg", "Success over the step budget"},
                                     std::pair{"curve_threshold.svg", "Success over the distance threshold"}})
      if (fs::exists(dir / file)) md += "![" + std::string(what) + "](" + UrlPath(Link(dir / file, page)) + ")\n\n";
    std::vector<fs::path> maps;
    if (fs::is_directory(dir / "maps"))
      for (const auto& e : fs::directory_iterator(dir / "maps"))
        if (e.path().extension() == ".svg") maps.push_back(e.path());
    std::sort(maps.begin(), maps.end());
    if (!maps.empty()) {
      md += "Trajectory maps (start green, target orange, one colour per agent):\n\n";
      for (const auto& m : maps) md += "![" + MarkdownText(m.stem().string()) + "](" + UrlPath(Link(m, page)) + ")\n";
      md += "\n";
    }
  }
  return md;
}

}  // namespace mjnav::results
