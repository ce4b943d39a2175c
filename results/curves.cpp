#include "results/curves.h"

#include <cmath>
#include <cstdio>

#include "benchmark/scene_graph.h"
#include "core/text_sinks.h"

namespace mjnav::results {

std::vector<double> SuccessByBudget(const std::vector<benchmark::EpisodeResult>& episodes, int max_steps) {
  std::vector<double> sr(size_t(std::max(0, max_steps)), 0.0);
  if (episodes.empty()) return sr;
  for (const auto& e : episodes) {
    if (!e.success) continue;
    for (size_t t = e.actions.size() == 0 ? 0 : e.actions.size() - 1; t < sr.size(); ++t) sr[t] += 1;
  }
  for (double& v : sr) v *= 100.0 / double(episodes.size());
  return sr;
}

std::vector<double> SuccessByThreshold(const std::vector<const dataset::Dataset*>& scenes,
                                       const std::vector<benchmark::EpisodeResult>& episodes,
                                       const std::vector<double>& thresholds, double angle_deg,
                                       benchmark::HeadingTest test) {
  std::vector<double> sr(thresholds.size(), 0.0);
  if (episodes.empty()) return sr;
  for (const auto& e : episodes) {
    const dataset::Dataset& d = *scenes[size_t(e.task.scene)];
    for (size_t k = 0; k < thresholds.size(); ++k)
      for (int s : e.states)
        if (benchmark::InGoalRegion(d, s, e.task.target, thresholds[k], angle_deg, test)) {
          sr[k] += 1;
          break;
        }
  }
  for (double& v : sr) v *= 100.0 / double(episodes.size());
  return sr;
}

Curve CurveOverRuns(const std::string& agent, const std::vector<double>& x, const std::vector<std::vector<double>>& runs) {
  Curve c{agent, x, std::vector<double>(x.size(), 0.0), std::vector<double>(x.size(), 0.0)};
  if (runs.empty()) return c;
  for (size_t i = 0; i < x.size(); ++i) {
    for (const auto& r : runs) c.mean[i] += r[i];
    c.mean[i] /= double(runs.size());
    if (runs.size() < 2) continue;
    for (const auto& r : runs) c.std[i] += (r[i] - c.mean[i]) * (r[i] - c.mean[i]);
    c.std[i] = std::sqrt(c.std[i] / double(runs.size() - 1));
  }
  return c;
}

std::string CurvesCsv(const std::vector<Curve>& curves, const std::string& x_name) {
  // Fractions, as every file scripts read (the curves hold percent, as the plots draw them).
  std::string s = "agent," + x_name + ",sr_fraction_mean,sr_fraction_std\n";
  for (const auto& c : curves)
    for (size_t i = 0; i < c.x.size(); ++i) {
      char line[256];
      std::snprintf(line, sizeof line, ",%g,%.4f,%.4f\n", c.x[i], c.mean[i] / 100, c.std[i] / 100);
      s += CsvField(c.agent) + line;  // the agent's name from its run or module: one quoted field
    }
  return s;
}

}  // namespace mjnav::results
