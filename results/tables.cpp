#include "results/tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/text_sinks.h"
#include "results/svg_plot.h"

namespace mjnav::results {

namespace {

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
  return MeanAndStd(v);
}

double SuccessRate(const benchmark::Scores& s) { return s.success_rate; }
double SplMetric(const benchmark::Scores& s) { return s.spl_metric; }
double SplActions(const benchmark::Scores& s) { return s.spl_actions; }
double Collisions(const benchmark::Scores& s) { return s.collisions; }
double Length(const benchmark::Scores& s) { return s.length; }
double StopsPercent(const benchmark::Scores& s) { return s.episodes ? 100.0 * s.stops / s.episodes : std::nan(""); }
double StopPrecision(const benchmark::Scores& s) { return s.stop_precision; }
double StopRecall(const benchmark::Scores& s) { return s.stop_recall; }

/// A JSON number, or null for NaN (JSON has no NaN).
Json NumberOrNull(double x) { return std::isnan(x) ? Json(nullptr) : Json(x); }

}  // namespace

MeanStd MeanAndStd(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  MeanStd m;
  m.n = int(v.size());
  if (v.empty()) return {std::nan(""), std::nan(""), 0};
  for (double x : v) m.mean += x;
  m.mean /= v.size();
  for (double x : v) m.std += (x - m.mean) * (x - m.mean);
  m.std = v.size() > 1 ? std::sqrt(m.std / (v.size() - 1)) : 0.0;
  return m;
}

std::string FormatMeanStd(const MeanStd& m, bool several_seeds) {
  char text[48];
  if (std::isnan(m.mean))
    std::snprintf(text, sizeof text, "-");
  else if (several_seeds)
    std::snprintf(text, sizeof text, "%.1f \u00b1 %.1f", m.mean, m.std);
  else
    std::snprintf(text, sizeof text, "%.1f", m.mean);
  return text;
}

std::string RowName(const std::string& agent, size_t runs) {
  return DisplayName(agent) + (runs > 1 ? " (" + std::to_string(runs) + " seeds)" : "");
}

std::map<std::string, benchmark::Scores> ScoreByGroup(const std::vector<benchmark::EpisodeResult>& episodes) {
  std::map<std::string, std::vector<benchmark::EpisodeResult>> by;
  for (const auto& e : episodes) by[e.task.group].push_back(e);
  std::map<std::string, benchmark::Scores> out;
  for (const auto& [g, list] : by) out[g] = benchmark::Score(list);
  out["Average"] = benchmark::Score(episodes);
  return out;
}

std::string DisplayName(const std::string& agent) {
  if (agent == "random") return "Random Walk";
  if (agent == "oracle") return "Oracle (fewest actions)";
  return agent;
}

const char* SplDefinition(SplKind kind) {
  return kind == SplKind::kActions
             ? "SPL in actions, the paper's: L = fewest actions to the target view, P = actions taken, turns "
               "included, stop not (the oracle takes the fewest actions: 100)"
             : "metric SPL, Habitat's: L = geodesic metres to the target position, P = metres travelled, turns "
               "travel nothing (the oracle takes the fewest actions, not metres: on scans below 100)";
}

std::vector<TextTable> PaperTables(const std::vector<AgentScores>& agents,
                                   const std::vector<std::string>& groups, const std::string& caption,
                                   bool semantic) {
  const bool seeds = std::any_of(agents.begin(), agents.end(), [](const AgentScores& a) { return a.runs.size() > 1; });
  // Percent, as the paper prints them.
  auto percent = [](MeanStd m) {
    m.mean *= 100;
    m.std *= 100;
    return m;
  };
  auto cell = [&](const AgentScores& a, const std::string& group, bool sr, double (*spl)(const benchmark::Scores&)) {
    auto one = [&](const MeanStd& m) { return FormatMeanStd(percent(m), a.runs.size() > 1); };
    const std::string success = one(Metric(a, group, SuccessRate));
    if (!spl) return success;
    return sr ? success + " / " + one(Metric(a, group, spl)) : one(Metric(a, group, spl));
  };
  auto table = [&](const std::string& title, bool sr, double (*spl)(const benchmark::Scores&), const std::string& what) {
    TextTable t;
    t.caption = title;
    t.header.push_back("");
    for (const auto& g : groups) t.header.push_back(g);
    t.header.push_back("Avg.");
    for (const auto& a : agents) {
      std::vector<std::string> row{RowName(a.agent, a.runs.size())};
      for (const auto& c : Columns(groups)) row.push_back(cell(a, c, sr, spl));
      t.rows.push_back(row);
    }
    t.note = "Cells: " + what + (seeds ? "; mean \u00b1 standard deviation over training seeds." : ".");
    return t;
  };
  const std::string actions = SplDefinition(SplKind::kActions), metric = SplDefinition(SplKind::kMetric);
  if (semantic)
    return {table(caption + ": success rate", true, nullptr, "success rate (%)"),
            table(caption + ": SPL in actions", false, SplActions,
                  "SPL (%) in actions, the paper's, with L the fewest actions to the goal region"),
            table(caption + ": metric SPL", false, SplMetric,
                  "metric SPL (%), Habitat's, with L the geodesic metres to the goal region")};
  return {table(caption + ": SR / SPL in actions", true, SplActions, "success rate (%) / " + actions),
          table(caption + ": metric SPL", false, SplMetric, metric)};
}

TextTable StopTable(const std::vector<AgentScores>& agents, const std::string& caption) {
  TextTable t;
  t.caption = caption;
  t.header = {"", "stops (% of episodes)", "stop precision (%)", "stop recall (%)"};
  bool seeds = false;
  for (const auto& a : agents) {
    seeds = seeds || a.runs.size() > 1;
    std::vector<std::string> row{RowName(a.agent, a.runs.size())};
    for (auto field : {StopsPercent, StopPrecision, StopRecall}) {
      MeanStd m = Metric(a, "Average", field);
      if (field != StopsPercent) {
        m.mean *= 100;
        m.std *= 100;
      }
      row.push_back(FormatMeanStd(m, a.runs.size() > 1));
    }
    t.rows.push_back(row);
  }
  t.note = "Precision: stops inside the goal region / stops issued; recall: stops inside / episodes that "
           "reached the goal region (the start included); - where nothing was counted" +
           std::string(seeds ? "; mean \u00b1 standard deviation over training seeds." : ".");
  return t;
}

Json ScoresJson(const std::vector<AgentScores>& agents, const std::vector<std::string>& groups) {
  Json j = {{"units", kScoreUnits}, {"groups", Columns(groups)}, {"agents", Json::array()}};
  for (const auto& a : agents) {
    Json runs = Json::array();
    for (const auto& run : a.runs) {
      Json cells = Json::object();
      for (const auto& [group, s] : run)
        cells[group] = {{"episodes", s.episodes}, {"sr", s.success_rate}, {"spl_actions", s.spl_actions},
                        {"spl_metric", s.spl_metric}, {"collisions", s.collisions}, {"length", s.length},
                        {"stops", s.stops}, {"reached", s.reached}, {"stop_precision", NumberOrNull(s.stop_precision)},
                        {"stop_recall", NumberOrNull(s.stop_recall)}};
      runs.push_back(cells);
    }
    j["agents"].push_back({{"agent", DisplayName(a.agent)}, {"runs", runs}});
  }
  return j;
}

std::string MarkdownTables(const std::vector<TextTable>& tables) {
  std::string s;
  for (const TextTable& t : tables) {
    if (!s.empty()) s += "\n";
    if (!t.caption.empty()) s += PrintableText(t.caption) + "\n\n";
    s += "|";
    // Headers (groups) and the first column (agents) are names from the inputs: Markdown text.
    for (const auto& h : t.header) s += " " + (h.empty() ? std::string("agent") : MarkdownText(h)) + " |";
    s += "\n|";
    for (size_t i = 0; i < t.header.size(); ++i) s += "---|";
    s += "\n";
    for (const auto& row : t.rows) {
      s += "|";
      for (size_t k = 0; k < row.size(); ++k) s += " " + (k == 0 ? MarkdownText(row[k]) : PrintableText(row[k])) + " |";
      s += "\n";
    }
    s += "\n" + PrintableText(t.note) + "\n";
  }
  return s;
}

std::string HtmlTables(const std::vector<TextTable>& tables) {
  std::string s;
  for (const TextTable& t : tables) {
    s += "<table>\n<caption>" + XmlEscape(t.caption) + "</caption>\n<thead><tr>";
    for (const auto& h : t.header) s += "<th>" + XmlEscape(h) + "</th>";
    s += "</tr></thead>\n<tbody>\n";
    for (const auto& row : t.rows) {
      s += "<tr>";
      for (size_t k = 0; k < row.size(); ++k) s += (k == 0 ? "<th>" : "<td>") + XmlEscape(row[k]) + (k == 0 ? "</th>" : "</td>");
      s += "</tr>\n";
    }
    s += "</tbody>\n</table>\n<p class=\"note\">" + XmlEscape(t.note) + "</p>\n";
  }
  return s;
}

std::string LatexTables(const std::vector<TextTable>& tables) {
  const auto latex = LatexText;
  std::string s = "% Written by mjnav; needs \\usepackage{booktabs}.\n";
  for (const TextTable& t : tables) {
    s += "\\begin{table}[t]\n\\centering\n\\caption{" + latex(t.caption) + "}\n\\begin{tabular}{l" +
         std::string(t.header.size() - 1, 'c') + "}\n\\toprule\n";
    for (size_t k = 0; k < t.header.size(); ++k) s += (k ? " & " : "") + latex(t.header[k]);
    s += " \\\\\n\\midrule\n";
    for (const auto& row : t.rows) {
      for (size_t k = 0; k < row.size(); ++k) s += (k ? " & " : "") + latex(row[k]);
      s += " \\\\\n";
    }
    s += "\\bottomrule\n\\end{tabular}\n\\\\[2pt] {\\footnotesize " + latex(t.note) + "}\n\\end{table}\n";
  }
  return s;
}

std::string CsvTable(const std::vector<AgentScores>& agents, const std::vector<std::string>& groups) {
  std::string s = "agent,group,seeds,sr_fraction_mean,sr_fraction_std,spl_actions_fraction_mean,spl_actions_fraction_std,"
                  "spl_metric_fraction_mean,spl_metric_fraction_std,collisions_per_episode_mean,actions_per_episode_mean,"
                  "stop_precision_fraction_mean,stop_recall_fraction_mean\n";
  for (const auto& a : agents)
    for (const auto& c : Columns(groups)) {
      MeanStd sr = Metric(a, c, SuccessRate), spl_a = Metric(a, c, SplActions), spl_m = Metric(a, c, SplMetric);
      char line[384];
      std::snprintf(line, sizeof line, ",%zu,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%.2f,%.4f,%.4f\n",
                    a.runs.size(), sr.mean, sr.std, spl_a.mean, spl_a.std, spl_m.mean, spl_m.std,
                    Metric(a, c, Collisions).mean, Metric(a, c, Length).mean, Metric(a, c, StopPrecision).mean,
                    Metric(a, c, StopRecall).mean);
      s += CsvField(a.agent) + "," + CsvField(c) + line;
    }
  return s;
}

}  // namespace mjnav::results
