#include "results/training_curves.h"

#include <algorithm>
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

/// A training log's header and rows, each row checked to have the header's fields.
struct Log {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  size_t Column(const std::filesystem::path& file, const char* name, const char* kind) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    MJNAV_FAIL(file.string() << ":1: no column '" << name << "' (not " << kind << " training log)");
  }
};

Log ReadLog(const std::filesystem::path& log_csv) {
  std::ifstream in(log_csv);
  MJNAV_CHECK(in, log_csv.string() << ": cannot read the training log");
  std::string line;
  MJNAV_CHECK(std::getline(in, line), log_csv.string() << ": empty (expected a header line)");
  Log log;
  log.header = Fields(line);
  for (int n = 2; std::getline(in, line); ++n) {
    log.rows.push_back(Fields(line));
    MJNAV_CHECK(log.rows.back().size() == log.header.size(),
                log_csv.string() << ":" << n << ": " << log.rows.back().size() << " fields, the header has " << log.header.size());
  }
  return log;
}

}  // namespace

std::vector<Curve> NeoNavTrainingCurves(const std::filesystem::path& log_csv) {
  const Log log = ReadLog(log_csv);
  const size_t stage = log.Column(log_csv, "stage", "a NeoNav"), epoch = log.Column(log_csv, "epoch", "a NeoNav"),
               accuracy = log.Column(log_csv, "accuracy", "a NeoNav");
  Curve curves[2] = {{"stage 1 (encoder + classifier)", {}, {}, {}}, {"stage 2 (whole model)", {}, {}, {}}};
  std::vector<double> sum[2], count[2];
  for (size_t r = 0; r < log.rows.size(); ++r) {
    const int n = int(r) + 2;
    const int s = int(Number(log.rows[r][stage], log_csv, n, "stage"));
    const int e = int(Number(log.rows[r][epoch], log_csv, n, "epoch"));
    MJNAV_CHECK((s == 1 || s == 2) && e >= 1 && e <= 100000, log_csv.string() << ":" << n << ": stage " << s << " epoch " << e << " out of range");
    auto& su = sum[s - 1];
    auto& co = count[s - 1];
    if (int(su.size()) < e) su.resize(size_t(e), 0), co.resize(size_t(e), 0);
    su[size_t(e - 1)] += 100 * Number(log.rows[r][accuracy], log_csv, n, "accuracy");
    co[size_t(e - 1)] += 1;
  }
  const int stage1_epochs = int(sum[0].size());
  for (int s = 0; s < 2; ++s)
    for (size_t e = 0; e < sum[s].size(); ++e) {
      if (count[s][e] == 0) continue;
      curves[s].x.push_back(double(e + 1 + (s == 1 ? stage1_epochs : 0)));
      curves[s].mean.push_back(sum[s][e] / count[s][e]);
      curves[s].std.push_back(0);
    }
  return {curves[0], curves[1]};
}

std::vector<Curve> ActorCriticTrainingCurves(const std::filesystem::path& log_csv) {
  const Log log = ReadLog(log_csv);
  auto column = [&](const char* name) { return log.Column(log_csv, name, "an actor-critic"); };
  const size_t phase = column("phase"), update = column("update"), sr = column("success_rate"), spl = column("spl");
  Curve success{"success rate", {}, {}, {}}, path{"SPL", {}, {}, {}};
  for (size_t r = 0; r < log.rows.size(); ++r) {
    const int n = int(r) + 2;
    const std::vector<std::string>& f = log.rows[r];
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

void WriteNeoNavTrainingCurves(const std::filesystem::path& log_csv, const std::filesystem::path& svg,
                               const std::string& agent) {
  std::vector<Curve> curves = NeoNavTrainingCurves(log_csv);
  curves.erase(std::remove_if(curves.begin(), curves.end(), [](const Curve& c) { return c.x.empty(); }), curves.end());
  if (curves.empty()) return;
  WriteFileAtomic(svg, LinePlotSvg(curves, {agent + ": action accuracy on the training batches per epoch", "epoch",
                                            "action accuracy (%)"}));
}

void WriteTrainingCurves(const std::filesystem::path& log_csv, const std::filesystem::path& svg,
                         const std::string& agent) {
  const std::vector<Curve> curves = ActorCriticTrainingCurves(log_csv);
  if (curves[0].x.empty()) return;
  WriteFileAtomic(svg, LinePlotSvg(curves, {agent + ": training episodes over the actor-critic updates",
                                            "actor-critic update", "success rate, SPL (%)"}));
}

}  // namespace mjnav::results
