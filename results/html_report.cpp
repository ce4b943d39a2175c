#include "results/html_report.h"

#include <algorithm>
#include <map>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "dataset/contact_sheet.h"
#include "dataset/native_format.h"
#include "results/svg_plot.h"

namespace mjnav::results {

namespace fs = std::filesystem;

namespace {

constexpr int kMapsPerSection = 3;

const char* kStyle = R"(body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}
.scroll{overflow-x:auto;max-width:100%}table{border-collapse:collapse;margin:.8em 0}caption{text-align:left;font-weight:bold;padding:.3em 0}
th,td{border:1px solid #ccc;padding:.25em .6em;text-align:right}th:first-child{text-align:left}
thead th{background:#f3f3f3}.note{color:#555;font-size:.9em;margin-top:0}
.meta td,.meta th{text-align:left;font-size:.9em}.meta td{font-family:monospace;word-break:break-all}
figure{margin:1em 0}figure svg,figure img{max-width:100%;height:auto;border:1px solid #eee}
.maps figure{margin:1.5em 0}
nav li{margin:.15em 0}figcaption{color:#555;font-size:.9em})";

// Each image and SVG must show: the page marks itself, so a browser test (or a reader's
// console) can tell a broken picture at once.
const char* kRenderCheck = R"(<script>
window.addEventListener("load", function () {
  var broken = [];
  document.querySelectorAll("img, svg").forEach(function (e, i) {
    var r = e.getBoundingClientRect();
    if (!(r.width > 0 && r.height > 0) || (e.tagName === "IMG" && !(e.naturalWidth > 0))) broken.push(i);
  });
  document.body.setAttribute("data-pictures", String(document.querySelectorAll("img, svg").length));
  document.body.setAttribute("data-broken", broken.join(","));
  // How wide the page is (wider than the window: something is cut off) and how much the
  // trajectory maps are shrunk (their labels' size on screen).
  document.body.setAttribute("data-scroll-width", String(document.documentElement.scrollWidth));
  var scale = 1;
  document.querySelectorAll("img.map").forEach(function (e) {
    if (e.naturalWidth > 0) scale = Math.min(scale, e.getBoundingClientRect().width / e.naturalWidth);
  });
  document.body.setAttribute("data-map-scale", scale.toFixed(3));
});
</script>
)";

std::string Escape(const std::string& text) { return XmlEscape(text); }

std::string Base64(const std::string& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t n = uint32_t(uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) n |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) n |= uint32_t(uint8_t(bytes[i + 2]));
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

// An SVG file as an image of the page. A folder's files are not trusted: an SVG inlined in
// the page could run a <script> or an onload, one loaded as an <img> never runs anything.
std::string SvgImage(const fs::path& file, const std::string& alt, const std::string& css_class = "") {
  const std::string svg = ReadFile(file);
  MJNAV_CHECK(svg.find("<svg") != std::string::npos, file.string() << ": not an SVG document");
  return "<img" + (css_class.empty() ? std::string() : " class=\"" + css_class + "\"") + " alt=\"" + Escape(alt) +
         "\" src=\"data:image/svg+xml;base64," + Base64(svg) + "\">";
}

// table.html as mjnav bench writes it (HtmlTables): tables, captions, rows, cells and notes
// of escaped text. Anything else (a script, an attribute, an iframe) is refused, not pasted.
std::string CheckedTableHtml(const fs::path& file) {
  static const std::set<std::string> kTags = {"<table>", "</table>", "<caption>", "</caption>", "<thead>",
                                              "</thead>", "<tbody>", "</tbody>", "<tr>", "</tr>", "<th>",
                                              "</th>", "<td>", "</td>", "<p class=\"note\">", "</p>"};
  const std::string html = ReadFile(file);
  for (size_t at = html.find('<'); at != std::string::npos; at = html.find('<', at + 1)) {
    const size_t end = html.find('>', at);
    const std::string tag = html.substr(at, end == std::string::npos ? std::string::npos : end - at + 1);
    MJNAV_CHECK(kTags.count(tag), file.string() << ": markup '" << tag.substr(0, 40)
                                               << "' is not what mjnav bench writes (tables of text); not put in the report");
  }
  return html;
}

/// Whether two files hold the same bytes (both readable).
bool SameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (!fs::is_regular_file(a, ec) || !fs::is_regular_file(b, ec)) return false;
  return ReadFile(a) == ReadFile(b);
}

std::string Figure(const std::string& picture, const std::string& caption) {
  return "<figure>" + picture + "<figcaption>" + Escape(caption) + "</figcaption></figure>\n";
}

struct BenchFolder {
  fs::path dir;
  Json results;   // suite, stop, agents (with their runs)
  Json run_info;  // null for folders of older mjnav versions
  std::string title;
  int order = 0;  // PaperOrderOf
};

// run_info.json and results.json are read for display only: a member that is missing or of
// another type shows as empty or 0, never reads out of bounds (no operator[] on const JSON).
const Json& Member(const Json& j, const char* key) {
  static const Json kNull;
  if (!j.is_object()) return kNull;
  const auto it = j.find(key);
  return it == j.end() ? kNull : *it;
}
std::string Text(const Json& j, const char* key) {
  const Json& v = Member(j, key);
  return v.is_string() ? v.get<std::string>() : "";
}
double Number(const Json& j, const char* key) {
  const Json& v = Member(j, key);
  return v.is_number() ? v.get<double>() : 0;
}
std::string Count(const Json& j, const char* key) {
  const Json& v = Member(j, key);
  return std::to_string(v.is_number_integer() ? v.get<int64_t>() : 0);
}
const Json& Items(const Json& j, const char* key) {
  static const Json kEmpty = Json::array();
  const Json& v = Member(j, key);
  return v.is_array() ? v : kEmpty;
}

std::string Anchor(size_t k) { return "run" + std::to_string(k); }

std::string MetaRow(const std::string& key, const std::string& value) {
  return "<tr><th>" + Escape(key) + "</th><td>" + Escape(value) + "</td></tr>";
}

std::string RunMetadata(const BenchFolder& b) {
  std::string s = "<table class=\"meta\">";
  s += MetaRow("folder", b.dir.string());
  const Json& r = b.run_info;
  if (r.is_null()) return s + MetaRow("run_info.json", "missing (written by mjnav bench since 0.1)") + "</table>\n";
  s += MetaRow("software", "mjnav " + Text(r, "software_version"));
  s += MetaRow("command", Text(r, "command"));
  const Json& seed = Member(r, "seed");
  s += MetaRow("task seed", seed.is_number_unsigned() ? std::to_string(seed.get<uint64_t>()) : "?");
  const Json& split = Member(r, "split");
  if (split.is_object()) s += MetaRow("split", Text(split, "file") + "  (sha " + Text(split, "hash") + ")");
  std::string hashes;
  for (const Json& sc : Items(r, "scenes")) hashes += Text(sc, "name") + " " + Text(sc, "scene_hash") + "  ";
  if (!hashes.empty()) s += MetaRow("datasets (scene hash)", hashes);
  const Json& machine = Member(r, "machine");
  if (machine.is_object()) s += MetaRow("machine", Text(machine, "cpu") + ", " + Count(machine, "cpus") + " cpus");
  char wall[64];
  std::snprintf(wall, sizeof wall, "%.1f s", Number(r, "wall_time_s"));
  s += MetaRow("wall time", wall);
  return s + "</table>\n";
}

// Houses, states and objects of every scene the runs used, and a contact sheet of the first.
std::string DatasetSection(const std::vector<BenchFolder>& folders) {
  std::map<std::string, Json> scenes;  // by name: the run_info record
  fs::path first_file;
  for (const BenchFolder& b : folders) {
    for (const Json& sc : Items(b.run_info, "scenes")) {
      if (!sc.is_object()) continue;
      scenes.emplace(Text(sc, "name"), sc);
      if (first_file.empty()) first_file = Text(sc, "file");
    }
  }
  std::string s = "<section id=\"datasets\"><h2>Datasets</h2>\n";
  if (scenes.empty()) return s + "<p>No run_info.json in the folders: nothing recorded about the datasets.</p></section>\n";
  std::set<std::string> categories;
  for (const auto& [name, sc] : scenes)
    if (Member(sc, "objects").is_object())
      for (const auto& [category, count] : Member(sc, "objects").items()) categories.insert(category);
  s += "<div class=\"scroll\"><table><caption>" + std::to_string(scenes.size()) + (scenes.size() == 1 ? " scene" : " scenes") +
       "</caption><thead><tr><th>scene</th><th>nodes</th><th>states</th>";
  for (const auto& c : categories) s += "<th>" + Escape(c) + "</th>";
  s += "</tr></thead><tbody>\n";
  for (const auto& [name, sc] : scenes) {
    s += "<tr><th>" + Escape(name) + "</th><td>" + Count(sc, "nodes") + "</td><td>" + Count(sc, "states") + "</td>";
    for (const auto& c : categories) s += "<td>" + Count(Member(sc, "objects"), c.c_str()) + "</td>";
    s += "</tr>\n";
  }
  s += "</tbody></table></div>\n<p class=\"note\">Objects: instances per category in each scene.</p>\n";
  std::error_code ec;
  if (!first_file.empty() && fs::exists(first_file, ec)) {
    const dataset::Dataset data = dataset::ReadDataset(first_file);
    if (data.width > 0) {
      std::vector<int> states;
      for (int st = 0; st < data.num_states(); ++st)
        if (data.node[st] == 0) states.push_back(st);
      std::sort(states.begin(), states.end(),
                [&](int a, int b) { return data.heading_deg[a] < data.heading_deg[b]; });
      const Canvas sheet = dataset::DrawContactSheet(data, data.views, states);
      s += Figure("<img alt=\"contact sheet\" src=\"data:image/png;base64," + Base64(sheet.EncodePng()) + "\">",
                  data.scene + ", node 0: the views in heading order (RGB, depth, segmentation)");
    }
  }
  return s + "</section>\n";
}

/// `threshold_elsewhere`: another section (this suite's stop-off bench) shows the same
/// distance-threshold curve, which runs with stop off whatever the bench's stop.
std::string BenchSection(const BenchFolder& b, size_t k, const std::string& threshold_elsewhere) {
  std::string s = "<section id=\"" + Anchor(k) + "\"><h2>" + Escape(b.title) + "</h2>\n";
  s += "<details><summary>How this was run</summary>\n" + RunMetadata(b) + "</details>\n";
  s += "<div class=\"scroll\">" + CheckedTableHtml(b.dir / "table.html") + "</div>\n";
  if (fs::exists(b.dir / "curve_steps.svg"))
    s += Figure(SvgImage(b.dir / "curve_steps.svg", "Success over the step budget"), "Success over the step budget");
  if (fs::exists(b.dir / "curve_threshold.svg")) {
    const std::string what = "Success over the distance threshold (stop off, whatever this bench's stop)";
    s += threshold_elsewhere.empty() ? Figure(SvgImage(b.dir / "curve_threshold.svg", what), what)
                                     : "<p class=\"note\">Success over the distance threshold: the same curve as in <a href=\"#" +
                                           threshold_elsewhere + "\">the stop-off section</a> (it runs with stop off).</p>\n";
  }
  std::vector<fs::path> maps;
  if (fs::is_directory(b.dir / "maps"))
    for (const auto& e : fs::directory_iterator(b.dir / "maps"))
      if (e.path().extension() == ".svg") maps.push_back(e.path());
  std::sort(maps.begin(), maps.end());
  if (!maps.empty()) {
    s += "<h3>Trajectory maps</h3><p class=\"note\">Start green, target orange, one colour per agent; the "
         "folder's maps/ holds " + std::to_string(maps.size()) + ".</p><div class=\"maps\">\n";
    for (size_t m = 0; m < maps.size() && int(m) < kMapsPerSection; ++m)
      s += Figure(SvgImage(maps[m], maps[m].stem().string(), "map"), maps[m].stem().string());
    s += "</div>\n";
  }
  return s + "</section>\n";
}

// The training curves (training_curves.svg) of every run the folders scored, once each.
std::string TrainingSection(const std::vector<BenchFolder>& folders) {
  std::vector<std::pair<std::string, fs::path>> runs;
  std::set<std::string> seen;
  for (const BenchFolder& b : folders)
    for (const Json& a : Items(b.results, "agents")) {
      std::string run = Text(a, "run");
      // A relative run is relative to where bench ran (run_info.json's working_dir).
      if (!run.empty() && fs::path(run).is_relative() && !Text(b.run_info, "working_dir").empty())
        run = (fs::path(Text(b.run_info, "working_dir")) / run).lexically_normal().string();
      if (run.empty() || !seen.insert(run).second) continue;
      runs.push_back({Text(a, "agent"), run});
    }
  std::string s = "<section id=\"training\"><h2>Training</h2>\n";
  int shown = 0;
  for (const auto& [agent, run] : runs) {
    const fs::path svg = fs::path(run) / "training_curves.svg";
    std::error_code ec;
    if (!fs::exists(svg, ec)) continue;
    s += Figure(SvgImage(svg, agent), agent + ": " + run.string());
    ++shown;
  }
  if (shown == 0) s += "<p>No run of these folders wrote training curves (the actor-critic baselines do).</p>\n";
  return s + "</section>\n";
}

}  // namespace

int PaperOrder(const std::string& suite, bool stop) {
  static const std::vector<std::string> kSuites = {"cross-target", "cross-scene", "reversed", "semantic", "trained"};
  const auto it = std::find(kSuites.begin(), kSuites.end(), suite);
  return int(it - kSuites.begin()) * 2 + (stop ? 0 : 1);
}

int PaperOrderOf(const fs::path& dir) {
  for (const char* file : {"results.json", "run_info.json"}) {
    if (!fs::exists(dir / file)) continue;
    const Json j = ReadJsonFile(dir / file);
    const Json& stop = Member(j, "stop");
    return PaperOrder(Text(j, "suite"), stop.is_string() ? stop.get<std::string>() == "on" : !stop.is_boolean() || stop.get<bool>());
  }
  return 1000;
}

std::string BuildHtmlReport(const std::vector<fs::path>& dirs) {
  MJNAV_CHECK(!dirs.empty(), "report: give at least one results folder");
  std::vector<BenchFolder> folders;
  for (const fs::path& dir : dirs) {
    MJNAV_CHECK(fs::exists(dir / "results.json") && fs::exists(dir / "table.html"),
                dir.string() << ": no results.json and table.html (not a folder written by mjnav bench)");
    BenchFolder b;
    b.dir = dir;
    b.results = ReadJsonFile(dir / "results.json");
    if (fs::exists(dir / "run_info.json")) b.run_info = ReadJsonFile(dir / "run_info.json");
    const std::string table = ReadFile(dir / "table.html");
    const size_t a = table.find("<caption>"), e = table.find("</caption>");
    b.title = a != std::string::npos && e != std::string::npos ? table.substr(a + 9, e - a - 9) : dir.string();
    // The first table's caption less what its cells are (": SR / SPL in actions", ": success rate").
    for (const char* what : {": SR / SPL", ": success rate"}) b.title = b.title.substr(0, b.title.find(what));
    b.order = PaperOrderOf(dir);
    folders.push_back(std::move(b));
  }
  std::stable_sort(folders.begin(), folders.end(), [](const BenchFolder& x, const BenchFolder& y) {
    return x.order < y.order;
  });
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<title>mjnav benchmark report</title>\n<style>" + std::string(kStyle) +
                     "</style>\n</head>\n<body>\n<h1>mjnav benchmark report</h1>\n";
  html += "<p>Written by mjnav " MJNAV_VERSION " from " + std::to_string(folders.size()) +
          " bench folders. Cells are success rate / SPL in actions (the paper's definition), both in percent, as the "
          "NeoNav paper prints them; metric SPL (Habitat's) is in a table of its own under each; "
          "every episode is in each folder's results.json, its tasks in tasks.json (<code>mjnav bench --tasks</code> "
          "runs them again).</p>\n<nav><ul><li><a href=\"#datasets\">Datasets</a></li>\n";
  for (size_t k = 0; k < folders.size(); ++k)
    html += "<li><a href=\"#" + Anchor(k) + "\">" + Escape(folders[k].title) + "</a></li>\n";
  html += "<li><a href=\"#training\">Training</a></li></ul></nav>\n";
  html += DatasetSection(folders);
  for (size_t k = 0; k < folders.size(); ++k) {
    // A stop-on bench whose suite has a stop-off bench of the same tasks here: one curve.
    std::string elsewhere;
    const Json& stop = Member(folders[k].results, "stop");
    if (stop.is_boolean() && stop.get<bool>())
      for (size_t m = 0; m < folders.size(); ++m) {
        const Json& other = Member(folders[m].results, "stop");
        if (m != k && other.is_boolean() && !other.get<bool>() &&
            Text(folders[m].results, "suite") == Text(folders[k].results, "suite") &&
            SameFile(folders[m].dir / "tasks.json", folders[k].dir / "tasks.json"))
          elsewhere = Anchor(m);
      }
    html += BenchSection(folders[k], k, elsewhere);
  }
  html += TrainingSection(folders);
  html += kRenderCheck;
  return html + "</body>\n</html>\n";
}

}  // namespace mjnav::results
