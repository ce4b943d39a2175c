#include "study/study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <tuple>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/machine.h"
#include "core/text_sinks.h"
#include "results/html_report.h"
#include "results/tables.h"
#include "study/bench_scores.h"
#include "study/paper_numbers.h"
#include "study/study_claims.h"

namespace mjnav::study {

namespace fs = std::filesystem;

namespace {

using results::MeanAndStd;
using results::MeanStd;

/// A cell over an agent's seeds (results' formatting, as bench's tables).
std::string Format(const MeanStd& m, int seeds) { return results::FormatMeanStd(m, seeds > 1); }

std::string SrSpl(const AgentResult& a, const std::string& group, bool semantic) {
  auto it = a.cells.find(group);
  if (it == a.cells.end()) return "";
  const std::string sr = Format(MeanAndStd(it->second.sr), a.seeds);
  return semantic ? sr : sr + " / " + Format(MeanAndStd(it->second.spl), a.seeds);
}

std::string Title(const std::string& suite) {
  if (suite == "cross-target") return "Cross-target (novel targets in the training houses, by actions from the nearest trained target)";
  if (suite == "reversed") return "Path reversal (cross-scene tasks with start and target swapped)";
  if (suite == "semantic") return "Semantic goals (a category label; success rate only, as the paper)";
  return "Cross-scene (target views in the test houses, by category)";
}

int SuiteOrder(const std::string& suite) {
  const std::vector<std::string> order = {"cross-target", "cross-scene", "reversed", "semantic"};
  return int(std::find(order.begin(), order.end(), suite) - order.begin());
}

std::string Row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const auto& c : cells) s += " " + c + " |";
  return s + "\n";
}

std::string Header(const std::vector<std::string>& cells) {
  std::string s = Row(cells) + "|";
  for (size_t i = 0; i < cells.size(); ++i) s += "---|";
  return s + "\n";
}

/// The paper's cell for our column name ("Average" is the paper's "Avg.").
std::string PaperCell(const PaperTable& p, const std::vector<std::string>& cells, const std::string& group) {
  const std::string name = group == "Average" ? "Avg." : group;
  for (size_t k = 0; k < p.columns.size(); ++k)
    if (p.columns[k] == name) return cells[k];
  return "";
}

std::string AgentLabel(const AgentResult& a) { return results::RowName(a.agent, size_t(a.seeds)); }

std::string SuiteTable(const BenchResult& b, const StudySpec& spec) {
  const bool semantic = b.job.suite == "semantic";
  const SplitSpec& split = spec.Split(b.job.split);
  std::string s = "### " + Title(b.job.suite) + ", stop " + b.job.stop + "\n\n";
  s += "Split `" + split.name + "`: " + Houses(split.train) + " for training x " + std::to_string(split.targets_per_scene) +
       " target views, " + Houses(split.test) + " for testing. ";
  const PaperTable* paper = PaperTableFor(b.job.suite, b.job.stop);
  s += paper ? "Rows marked \"paper\" are the paper's numbers for the row above (" + paper->source + ").\n\n"
             : std::string(b.job.suite == "cross-target" ? "The paper gives these results as a figure, without numbers.\n\n"
                                                         : "The paper has no table for this setting.\n\n");
  std::vector<std::string> header = {"agent"};
  for (const auto& g : b.groups) header.push_back(g == "Average" ? "Avg." : g);
  s += Header(header);
  for (const auto& a : b.agents) {
    std::vector<std::string> row = {AgentLabel(a)};
    for (const auto& g : b.groups) row.push_back(SrSpl(a, g, semantic));
    s += Row(row);
    if (!paper) continue;
    const std::string name = PaperRowName(a.agent);
    auto it = paper->rows.find(name);
    if (name.empty() || it == paper->rows.end()) continue;
    std::vector<std::string> prow = {"↳ paper: " + name};
    for (const auto& g : b.groups) prow.push_back(PaperCell(*paper, it->second, g));
    s += Row(prow);
  }
  s += std::string("\nCells: ") +
       (semantic ? "success rate (%)" : "success rate (%) / " + std::string(results::SplDefinition(results::SplKind::kActions))) +
       "; mean ± standard deviation over training seeds where an agent has several. The paper's rows hold the same "
       "quantities (its authors' code counts SPL in actions). Metric SPL is in each bench's table.md.\n";
  if (b.job.stop == "on") {
    s += "\nHow the agents stop (all groups): precision = stops inside the goal region / stops issued; "
         "recall = stops inside / episodes that reached the goal region.\n\n";
    s += Header({"agent", "stop precision (%)", "stop recall (%)"});
    for (const auto& a : b.agents) {
      const Cell& c = a.cells.at("Average");
      MeanStd p = MeanAndStd(c.precision), r = MeanAndStd(c.recall);
      for (MeanStd* x : {&p, &r}) {
        x->mean *= 100;
        x->std *= 100;
      }
      s += Row({AgentLabel(a), Format(p, a.seeds), Format(r, a.seeds)});
    }
  }
  return s + "\n";
}

/// Tables over several splits of one suite and stop: the data-efficiency table.
std::string ScalingTable(const std::vector<const BenchResult*>& benches, const StudySpec& spec) {
  std::vector<const BenchResult*> b = benches;
  std::sort(b.begin(), b.end(), [](const BenchResult* x, const BenchResult* y) { return x->job.train_scenes > y->job.train_scenes; });
  std::string s = "### Data efficiency: " + Title(b[0]->job.suite) + ", stop " + b[0]->job.stop +
                  ", trained on fewer houses (average over the categories)\n\n";
  std::vector<std::string> header = {"agent"};
  for (const auto* x : b) header.push_back(Houses(x->job.train_scenes) + " (`" + x->job.split + "`)");
  s += Header(header);
  // The agents benched on two or more of the splits (the others have one cell).
  std::vector<std::string> agents;
  std::map<std::string, int> splits_of;
  for (const auto* x : b)
    for (const auto& a : x->agents) {
      if (++splits_of[a.agent] == 2) agents.push_back(a.agent);
    }
  for (const auto& name : agents) {
    std::vector<std::string> row = {name};
    for (const auto* x : b) {
      auto a = std::find_if(x->agents.begin(), x->agents.end(), [&](const AgentResult& r) { return r.agent == name; });
      row.push_back(a == x->agents.end() ? "" : SrSpl(*a, "Average", false));
    }
    s += Row(row);
  }
  if (const PaperTable* p = PaperTableFor("data-efficiency", b[0]->job.stop); p && b[0]->job.suite == "cross-scene") {
    s += "\nThe paper's (" + p->source + "):\n\n";
    std::vector<std::string> ph = {"agent"};
    ph.insert(ph.end(), p->columns.begin(), p->columns.end());
    s += Header(ph);
    for (const auto& row : p->order) {
      const std::vector<std::string>& cells = p->rows.at(row);
      std::vector<std::string> r = {row};
      r.insert(r.end(), cells.begin(), cells.end());
      s += Row(r);
    }
  }
  (void)spec;
  return s + "\nCells: success rate (%) / SPL in actions (%, the paper's), mean ± standard deviation over training seeds.\n\n";
}

Json Summary(const std::vector<BenchResult>& benches) {
  Json records = Json::array();
  for (const auto& b : benches)
    for (const auto& a : b.agents) {
      const Cell& c = a.cells.at("Average");
      MeanStd sr = MeanAndStd(c.sr), spl = MeanAndStd(c.spl), p = MeanAndStd(c.precision), r = MeanAndStd(c.recall);
      auto num = [](double x) { return std::isnan(x) ? Json(nullptr) : Json(std::round(x * 1e4) / 1e4); };
      // Fractions, as scores.json and table.csv (the cells hold percent).
      records.push_back({{"suite", b.job.suite}, {"stop", b.job.stop}, {"split", b.job.split},
                         {"train_scenes", b.job.train_scenes}, {"agent", a.agent}, {"sr_mean", num(sr.mean / 100)},
                         {"sr_std", num(sr.std / 100)}, {"spl_actions_mean", num(spl.mean / 100)},
                         {"spl_actions_std", num(spl.std / 100)},
                         {"stop_precision", b.job.stop == "on" ? num(p.mean) : Json(nullptr)},
                         {"stop_recall", b.job.stop == "on" ? num(r.mean) : Json(nullptr)}, {"seeds", a.seeds}});
    }
  return records;
}

std::string Machine() {
  const MachineInfo m = ThisMachine();
  return m.cpu + ", " + std::to_string(m.cpus) + " CPUs";
}

std::string Duration(double s) {
  char t[32];
  std::snprintf(t, sizeof t, "%d min %02d s", int(s) / 60, int(s) % 60);
  return t;
}

}  // namespace

void WriteStudyReport(const StudySpec& spec, const Plan& plan, const fs::path& study_dir, const StudyRunInfo& info) {
  std::vector<BenchResult> benches;
  for (const auto& b : plan.benches) benches.push_back(ReadBench(study_dir, plan, b, spec));
  std::stable_sort(benches.begin(), benches.end(), [](const BenchResult& x, const BenchResult& y) {
    return std::make_tuple(SuiteOrder(x.job.suite), x.job.stop != "on", -x.job.train_scenes) <
           std::make_tuple(SuiteOrder(y.job.suite), y.job.stop != "on", -y.job.train_scenes);
  });
  const std::string main = spec.splits.front().name;
  std::string tables = "# " + spec.name + ": the paper's tables on mjnav's houses\n\n";
  for (const auto& b : benches)
    if (b.job.split == main) tables += SuiteTable(b, spec);
  std::map<std::pair<std::string, std::string>, std::vector<const BenchResult*>> by_suite;
  for (const auto& b : benches) by_suite[{b.job.suite, b.job.stop}].push_back(&b);
  for (const auto& [key, list] : by_suite)
    if (list.size() > 1) tables += ScalingTable(list, spec);
  for (const auto& b : benches)
    if (b.job.split != main && by_suite[{b.job.suite, b.job.stop}].size() == 1) tables += SuiteTable(b, spec);
  const Claims claims = TestClaims(benches, spec);
  tables += "## The paper's claims on these numbers\n\nA difference smaller than two standard errors is a tie "
            "(standard error over seeds, std / sqrt(n); with one seed, the binomial error of the episodes).\n\n" +
            claims.text;
  WriteFileAtomic(study_dir / "tables.md", tables);
  WriteJsonFile(study_dir / "summary.json", {{"study", spec.name},
                                             {"units", "sr, spl_actions, stop_precision, stop_recall: fractions in [0, 1]"},
                                             {"records", Summary(benches)}, {"claims", claims.json}});

  // The page: how it was run, the tables, the curves and the training curves (copied into figures/).
  EnsureRealDir(study_dir / "figures");
  std::string page = "# Study " + spec.name + "\n\n" + (spec.description.empty() ? "" : spec.description + "\n\n");
  // One line of code; a command holding a backtick (a folder's name) cannot be a code span.
  const std::string command = PrintableText(info.command);
  page += "- Command: " + (command.find('`') == std::string::npos ? "`" + command + "`" : MarkdownText(command)) +
          "\n- Machine: " + Machine() + "\n- Software: mjnav " + MJNAV_VERSION +
          "\n- Wall time: " + Duration(info.job_s) + " of jobs (" + std::to_string(plan.jobs.size()) + " jobs; " +
          std::to_string(info.reused) + " of them were done before this invocation, which took " +
          Duration(info.session_s) + ")\n- Every job's command and log: `jobs/*/command.txt`, `jobs/*/log.txt`\n\n";
  page += tables.substr(tables.find("\n\n") + 2);
  page += "\n## Curves\n\n";
  for (const auto& b : benches) {
    for (const char* curve : {"curve_steps", "curve_threshold"}) {
      const fs::path from = study_dir / b.dir / (std::string(curve) + ".svg");
      if (!fs::exists(from)) continue;
      const std::string name = FileNamePart(b.job.suite + "_stop_" + b.job.stop + "_" + b.job.split + "_" + curve) + ".svg";
      WriteFileAtomic(study_dir / "figures" / name, ReadFile(from));  // never through a link there
      page += "![" + b.job.suite + ", stop " + b.job.stop + ", " + b.job.split + ": " + curve + "](figures/" + name + ")\n\n";
    }
  }
  page += "## Training curves\n\n";
  for (const auto& [agent, jobs] : plan.trains)
    for (int j : jobs) {
      const fs::path from = study_dir / plan.jobs[size_t(j)].dir / "run" / "training_curves.svg";
      if (!fs::exists(from)) continue;
      const std::string name = "training_" + fs::path(plan.jobs[size_t(j)].dir).filename().string() + ".svg";
      WriteFileAtomic(study_dir / "figures" / name, ReadFile(from));  // never through a link there
      page += "![" + plan.jobs[size_t(j)].label + "](figures/" + name + ")\n\n";
    }
  WriteFileAtomic(study_dir / "study.md", page);
  // The HTML report of every bench (tables, curves, trajectory maps, training curves).
  std::vector<fs::path> dirs;
  for (const auto& b : benches) dirs.push_back(study_dir / b.dir);
  WriteFileAtomic(study_dir / "report.html", results::BuildHtmlReport(dirs));
}

}  // namespace mjnav::study
