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
#include "study/paper_numbers.h"

namespace mjnav::study {

namespace fs = std::filesystem;

namespace {

/// One agent's scores in one group, per run (training seed).
struct Cell {
  std::vector<double> sr, spl;           // SR and SPL in actions (the paper's), in %
  std::vector<double> precision, recall;  // fractions (NaN: none)
  int episodes = 0;                                // per run
};

struct AgentResult {
  std::string agent;
  bool baseline = false;  ///< its registry row's (through the study's agent)
  int seeds = 0;
  std::map<std::string, Cell> cells;
};

struct BenchResult {
  BenchJob job;
  std::string dir;  // the bench folder, relative to the study folder
  std::vector<std::string> groups;  // "Average" last
  std::vector<AgentResult> agents;
};

using results::MeanAndStd;
using results::MeanStd;

std::string Houses(int n) { return std::to_string(n) + (n == 1 ? " house" : " houses"); }

double NumberOrNan(const Json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

BenchResult ReadBench(const fs::path& study_dir, const Plan& plan, const BenchJob& b, const StudySpec& spec) {
  BenchResult r;
  r.job = b;
  r.dir = plan.jobs[size_t(b.job)].dir + "/bench";
  const fs::path file = study_dir / r.dir / "scores.json";
  const Json j = ReadJsonFile(file);
  JsonField root(j, file.string());
  for (size_t i = 0; i < root["groups"].Size(); ++i) r.groups.push_back(root["groups"][i].String());
  // The bench lists its agents in the order of its --agent flags: the study's order.
  if (root["agents"].Size() != b.agents.size())
    root["agents"].Fail("has " + std::to_string(root["agents"].Size()) + " agents, the study's bench " +
                        std::to_string(b.agents.size()));
  for (size_t a = 0; a < root["agents"].Size(); ++a) {
    JsonField agent = root["agents"][a];
    AgentResult out;
    out.agent = agent["agent"].String();
    const std::string& name = b.agents[a];
    out.baseline = name != "random" && name != "oracle" && spec.Agent(name).baseline;
    out.seeds = int(agent["runs"].Size());
    for (size_t k = 0; k < agent["runs"].Size(); ++k)
      for (const auto& g : r.groups) {
        const JsonField c = agent["runs"][k][g];
        Cell& cell = out.cells[g];
        cell.sr.push_back(100 * c["sr"].NumberIn(0, 1));
        cell.spl.push_back(100 * c["spl_actions"].NumberIn(0, 1));
        cell.precision.push_back(NumberOrNan(c["stop_precision"].raw()));
        cell.recall.push_back(NumberOrNan(c["stop_recall"].raw()));
        cell.episodes = c["episodes"].Int(0);
      }
    r.agents.push_back(out);
  }
  return r;
}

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

// ---- claims ----

struct Score {
  bool found = false;
  std::string agent;
  double mean = 0, se = 0, std = 0;
  int seeds = 0;
};

/// An agent's average SR with its standard error: over seeds (std / sqrt(n)) with two or more,
/// else the binomial error of its episodes.
Score AverageSr(const BenchResult* b, const std::function<bool(const std::string&)>& match) {
  Score s;
  if (!b) return s;
  for (const auto& a : b->agents) {
    if (!match(a.agent)) continue;
    const Cell& c = a.cells.at("Average");
    MeanStd st = MeanAndStd(c.sr);
    s.found = true;
    s.agent = a.agent;
    s.mean = st.mean;
    s.std = st.std;
    s.seeds = st.n;
    const double p = st.mean / 100;
    s.se = st.n > 1 ? st.std / std::sqrt(double(st.n)) : 100 * std::sqrt(std::max(0.0, p * (1 - p)) / std::max(1, c.episodes));
    return s;
  }
  return s;
}

std::string Number(double x) {
  char t[32];
  std::snprintf(t, sizeof t, "%.1f", x);
  return t;
}

std::string Describe(const Score& s) {
  return s.agent + " " + Number(s.mean) + (s.seeds > 1 ? " ± " + Number(s.std) : "") + " (SE " + Number(s.se) + ")";
}

enum class Outcome { kHolds, kTie, kFails };

/// Whether "a is ahead of b by at least `margin` SR points" holds, ties (|difference| < 2 SE)
/// or fails; `text` gets the verdict and the numbers.
Outcome Verdict(const Score& a, const Score& b, double margin, std::string* text) {
  const double diff = a.mean - b.mean, se = std::sqrt(a.se * a.se + b.se * b.se);
  const Outcome o = std::fabs(diff) < 2 * se ? Outcome::kTie : diff >= margin && diff > 0 ? Outcome::kHolds : Outcome::kFails;
  *text += std::string(o == Outcome::kHolds ? "holds" : o == Outcome::kTie ? "tie" : "does not hold") + " (difference " +
           Number(diff) + " points, 2 SE = " + Number(2 * se) + ")";
  return o;
}

/// Several comparisons together: holds if all hold, does not hold if one fails, else a tie.
struct Overall {
  bool fails = false, ties = false;
  void Add(Outcome o) {
    fails = fails || o == Outcome::kFails;
    ties = ties || o == Outcome::kTie;
  }
  std::string Text() const { return fails ? "does not hold" : ties ? "tie" : "holds"; }
};

bool IsNeoNav(const std::string& a) { return a == "NeoNav (cpu)" || a == "NeoNav (paper)"; }
/// NeoNav with a goal checker deciding stop (NeoNav+GC, any ablation or input).
bool IsGoalChecked(const std::string& a) { return a.rfind("NeoNav", 0) == 0 && a.find("+GC") != std::string::npos; }
std::function<bool(const std::string&)> StartsWith(const std::string& prefix) {
  return [prefix](const std::string& a) { return a.rfind(prefix, 0) == 0; };
}

struct Claims {
  std::string text;
  Json json = Json::array();
  void Add(const std::string& claim, const std::string& verdict, const std::string& evidence) {
    text += "- **" + claim + "**: " + verdict + ". " + evidence + "\n";
    json.push_back({{"claim", claim}, {"verdict", verdict}, {"evidence", evidence}});
  }
};

Claims TestClaims(const std::vector<BenchResult>& benches, const StudySpec& spec) {
  const std::string main = spec.splits.front().name;
  auto find = [&](const std::string& suite, const std::string& stop, const std::string& split) -> const BenchResult* {
    for (const auto& b : benches)
      if (b.job.suite == suite && b.job.stop == stop && b.job.split == split) return &b;
    return nullptr;
  };
  Claims c;
  for (const char* stop : {"on", "off"}) {
    const BenchResult* b = find("cross-scene", stop, main);
    Score neo = AverageSr(b, IsNeoNav);
    const std::string claim = std::string("NeoNav ahead of every baseline by >= 5 SR points, cross-scene, stop ") + stop;
    if (!neo.found) {
      c.Add(claim, "not tested", "the study has no such bench with NeoNav");
      continue;
    }
    Overall all;
    bool any = false;
    std::string evidence = Describe(neo) + " against";
    for (const auto& a : b->agents) {
      if (!a.baseline) continue;
      Score base = AverageSr(b, [&](const std::string& n) { return n == a.agent; });
      evidence += std::string(any ? ";" : "") + " " + Describe(base) + ": ";
      all.Add(Verdict(neo, base, 5, &evidence));
      any = true;
    }
    c.Add(claim, any ? all.Text() : "not tested", any ? evidence : "no baseline in the bench");
  }
  {
    const BenchResult* off = find("cross-scene", "off", main);
    Score neo = AverageSr(off, IsNeoNav), nomop = AverageSr(off, StartsWith("NeoNav-NoMoP")),
          nogen = AverageSr(off, StartsWith("NeoNav-NoGen")), front = AverageSr(off, StartsWith("NeoNav-FrontView"));
    if (neo.found && nomop.found && nogen.found && front.found) {
      Overall all;
      std::string e = Describe(neo) + " > " + Describe(nomop) + ": ";
      all.Add(Verdict(neo, nomop, 0, &e));
      e += "; " + Describe(nomop) + " > " + Describe(nogen) + ": ";
      all.Add(Verdict(nomop, nogen, 0, &e));
      e += "; " + Describe(nomop) + " > " + Describe(front) + ": ";
      all.Add(Verdict(nomop, front, 0, &e));
      c.Add("NeoNav > NoMoP > NoGen, FrontView (cross-scene, stop off)", all.Text(), e);
    } else {
      c.Add("NeoNav > NoMoP > NoGen, FrontView (cross-scene, stop off)", "not tested", "the bench lacks one of the four");
    }
    Score rgb = AverageSr(off, StartsWith("NeoNav (RGB,"));
    if (neo.found && rgb.found) {
      std::string e = Describe(neo) + " against " + Describe(rgb) + ": ";
      Overall all;
      all.Add(Verdict(neo, rgb, 0, &e));
      c.Add("Depth > RGB (NeoNav, cross-scene, stop off)", all.Text(), e);
    } else {
      c.Add("Depth > RGB (NeoNav, cross-scene, stop off)", "not tested", "the bench lacks NeoNav or NeoNav (RGB)");
    }
  }
  {
    std::vector<const BenchResult*> scaling;
    for (const auto& b : benches)
      if (b.job.suite == "cross-scene" && b.job.stop == "off") scaling.push_back(&b);
    std::sort(scaling.begin(), scaling.end(), [](const BenchResult* x, const BenchResult* y) { return x->job.train_scenes > y->job.train_scenes; });
    const std::string claim = "Graceful loss with fewer training scenes (NeoNav, cross-scene, stop off)";
    std::vector<Score> sr, random;
    for (const auto* b : scaling) {
      sr.push_back(AverageSr(b, IsNeoNav));
      random.push_back(AverageSr(b, [](const std::string& a) { return a == "Random Walk"; }));
    }
    if (scaling.size() >= 2 && std::all_of(sr.begin(), sr.end(), [](const Score& s) { return s.found; })) {
      // Graceful: never a drop beyond two standard errors from one size to the next larger one
      // reversed, and the fewest houses keep at least 2/3 of the SR of the most (paper: 35.1 / 47.9 = 0.73).
      bool holds = sr.back().mean >= 2.0 / 3.0 * sr.front().mean;
      std::string e;
      for (size_t k = 0; k < sr.size(); ++k) {
        e += Houses(scaling[k]->job.train_scenes) + ": " + Number(sr[k].mean) + (k + 1 < sr.size() ? ", " : "");
        if (k > 0 && sr[k].mean > sr[k - 1].mean + 2 * std::sqrt(sr[k].se * sr[k].se + sr[k - 1].se * sr[k - 1].se)) holds = false;
      }
      char ratio[64];
      std::snprintf(ratio, sizeof ratio, "; fewest / most = %.2f (>= 0.67 asked; paper 0.73)", sr.front().mean > 0 ? sr.back().mean / sr.front().mean : 0.0);
      e += ratio;
      // And still ahead of the random walk with the fewest houses (a loss to chance is not graceful).
      if (random.back().found) {
        e += "; with " + Houses(scaling.back()->job.train_scenes) + " against " + Describe(random.back()) + ": ";
        if (Verdict(sr.back(), random.back(), 0, &e) != Outcome::kHolds) holds = false;
      }
      c.Add(claim, holds ? "holds" : "does not hold", e);
    } else {
      c.Add(claim, "not tested", "needs NeoNav benched cross-scene, stop off, on two or more splits");
    }
  }
  {
    // The stop claims, for the paper's recipe and for each variant that adds a goal checker
    // (docs/PROTOCOL.md, "The goal checker"), each claim naming the row it was tested on.
    const BenchResult* on = find("cross-scene", "on", main);
    const BenchResult* target_on = find("cross-target", "on", main);
    auto is_random = [](const std::string& a) { return a == "Random Walk"; };
    std::vector<std::string> variants;
    if (on)
      for (const auto& a : on->agents) {
        const bool listed = std::find(variants.begin(), variants.end(), a.agent) != variants.end();
        if ((IsNeoNav(a.agent) || IsGoalChecked(a.agent)) && !listed) variants.push_back(a.agent);
      }
    Score random = AverageSr(on, is_random), random_target = AverageSr(target_on, is_random);
    for (const std::string& v : variants) {
      auto is_v = [&](const std::string& a) { return a == v; };
      Score neo = AverageSr(on, is_v);
      if (!neo.found || !random.found) continue;
      c.Add(v + " with stop at least 3x the random walk's SR (cross-scene)",
            neo.mean >= 3 * random.mean ? "holds" : "does not hold", Describe(neo) + " against " + Describe(random));
      for (const auto& a : on->agents)
        if (a.agent == v) {
          MeanStd p = MeanAndStd(a.cells.at("Average").precision);
          c.Add(v + "'s stop precision at least 50% (cross-scene)", !std::isnan(p.mean) && p.mean >= 0.5 ? "holds" : "does not hold",
                "stop precision " + (std::isnan(p.mean) ? std::string("undefined (no stop issued)") : Number(100 * p.mean) + "%"));
        }
      Score neo_target = AverageSr(target_on, is_v);
      if (neo_target.found && random_target.found)
        c.Add(v + " with stop at least 3x the random walk's SR (cross-target)",
              neo_target.mean >= 3 * random_target.mean ? "holds" : "does not hold",
              Describe(neo_target) + " against " + Describe(random_target));
    }
  }
  return c;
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
