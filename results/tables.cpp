#include "results/tables.h"

#include <cmath>
#include <cstdio>

namespace mjnav::results {

namespace {

struct MeanStd {
  double mean = 0, std = 0;
};

MeanStd Stats(const std::vector<double>& v) {
  MeanStd m;
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= v.size();
  for (double x : v) m.std += (x - m.mean) * (x - m.mean);
  m.std = v.size() > 1 ? std::sqrt(m.std / (v.size() - 1)) : 0.0;
  return m;
}

std::vector<std::string> Columns(const std::vector<std::string>& groups) {
  std::vector<std::string> c = groups;
  c.push_back("Average");
  return c;
}

MeanStd Metric(const AgentScores& a, const std::string& group, double (*field)(const benchmark::Scores&)) {
  std::vector<double> v;
  for (const auto& run : a.runs) {
    auto it = run.find(group);
    if (it != run.end()) v.push_back(field(it->second));
  }
  return Stats(v);
}

double SuccessPercent(const benchmark::Scores& s) { return 100.0 * s.success_rate; }
double Spl(const benchmark::Scores& s) { return s.spl; }
double SplActions(const benchmark::Scores& s) { return s.spl_actions; }
double Collisions(const benchmark::Scores& s) { return s.collisions; }
double Length(const benchmark::Scores& s) { return s.length; }

}  // namespace

std::map<std::string, benchmark::Scores> ScoreByGroup(const std::vector<benchmark::EpisodeResult>& episodes) {
  std::map<std::string, std::vector<benchmark::EpisodeResult>> by;
  for (const auto& e : episodes) by[e.task.group].push_back(e);
  std::map<std::string, benchmark::Scores> out;
  for (const auto& [g, list] : by) out[g] = benchmark::Score(list);
  out["Average"] = benchmark::Score(episodes);
  return out;
}

std::string MarkdownTable(const std::vector<AgentScores>& agents, const std::vector<std::string>& groups,
                          const std::string& caption) {
  std::string s = caption.empty() ? "" : caption + "\n\n";
  s += "| agent |";
  for (const auto& c : Columns(groups)) s += " " + c + " |";
  s += "\n|---|";
  for (size_t i = 0; i < groups.size() + 1; ++i) s += "---|";
  s += "\n";
  for (const auto& a : agents) {
    s += "| " + a.agent + (a.runs.size() > 1 ? " (" + std::to_string(a.runs.size()) + " seeds)" : "") + " |";
    for (const auto& c : Columns(groups)) {
      MeanStd sr = Metric(a, c, SuccessPercent), spl = Metric(a, c, Spl);
      char cell[96];
      if (a.runs.size() > 1)
        std::snprintf(cell, sizeof cell, " %.1f+-%.1f / %.3f+-%.3f |", sr.mean, sr.std, spl.mean, spl.std);
      else
        std::snprintf(cell, sizeof cell, " %.1f / %.3f |", sr.mean, spl.mean);
      s += cell;
    }
    s += "\n";
  }
  s += "\nCells: success rate (%) / SPL (metric lengths)";
  s += agents.empty() || agents.front().runs.size() <= 1 ? ".\n" : ", mean +- std over training seeds.\n";
  return s;
}

std::string CsvTable(const std::vector<AgentScores>& agents, const std::vector<std::string>& groups) {
  std::string s = "agent,group,seeds,sr_mean,sr_std,spl_mean,spl_std,spl_actions_mean,spl_actions_std,"
                  "collisions_mean,length_mean\n";
  for (const auto& a : agents)
    for (const auto& c : Columns(groups)) {
      MeanStd sr = Metric(a, c, SuccessPercent), spl = Metric(a, c, Spl), spl_a = Metric(a, c, SplActions);
      char line[320];
      std::snprintf(line, sizeof line, "\"%s\",\"%s\",%zu,%.2f,%.2f,%.4f,%.4f,%.4f,%.4f,%.3f,%.2f\n", a.agent.c_str(), c.c_str(),
                    a.runs.size(), sr.mean, sr.std, spl.mean, spl.std, spl_a.mean, spl_a.std,
                    Metric(a, c, Collisions).mean, Metric(a, c, Length).mean);
      s += line;
    }
  return s;
}

}  // namespace mjnav::results
