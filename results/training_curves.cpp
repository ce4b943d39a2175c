#include "results/training_curves.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "results/svg_plot.h"

namespace mjnav::results {

namespace {

std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

double Number(const std::string& text, const std::filesystem::path& file, int line, const char* column) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  MJNAV_CHECK(used == text.size() && used > 0 && std::isfinite(v),
              file.string() << ":" << line << ": " << column << ": '" << text << "' is not a number");
  return v;
}

}  // namespace

std::vector<Curve> ActorCriticTrainingCurves(const std::filesystem::path& log_csv) {
  std::ifstream in(log_csv);
  MJNAV_CHECK(in, log_csv.string() << ": cannot read the training log");
  std::string line;
  MJNAV_CHECK(std::getline(in, line), log_csv.string() << ": empty (expected a header line)");
  const std::vector<std::string> header = Fields(line);
  auto column = [&](const char* name) {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    MJNAV_FAIL(log_csv.string() << ":1: no column '" << name << "' (not an actor-critic training log)");
  };
  const size_t phase = column("phase"), update = column("update"), sr = column("success_rate"), spl = column("spl");
  Curve success{"success rate", {}, {}, {}}, path{"SPL", {}, {}, {}};
  for (int n = 2; std::getline(in, line); ++n) {
    const std::vector<std::string> f = Fields(line);
    MJNAV_CHECK(f.size() == header.size(), log_csv.string() << ":" << n << ": " << f.size() << " fields, the header has "
                                                              << header.size());
    if (f[phase] != "2" || f[sr].empty()) continue;
    const double x = Number(f[update], log_csv, n, "update");
    success.x.push_back(x);
    path.x.push_back(x);
    success.mean.push_back(100 * Number(f[sr], log_csv, n, "success_rate"));
    path.mean.push_back(100 * Number(f[spl], log_csv, n, "spl"));
  }
  success.std.assign(success.x.size(), 0);
  path.std.assign(path.x.size(), 0);
  return {success, path};
}

void WriteTrainingCurves(const std::filesystem::path& log_csv, const std::filesystem::path& svg,
                         const std::string& agent) {
  const std::vector<Curve> curves = ActorCriticTrainingCurves(log_csv);
  if (curves[0].x.empty()) return;
  WriteFileAtomic(svg, LinePlotSvg(curves, {agent + ": training episodes over the actor-critic updates",
                                            "actor-critic update", "success rate, SPL (%)"}));
}

}  // namespace mjnav::results
