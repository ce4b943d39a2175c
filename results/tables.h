#pragma once
// Benchmark tables in the paper's layout: rows are agents ("Random Walk", "NeoNav (cpu)"),
// columns the groups (categories or distance bins) and "Avg.", cells "SR / SPL" both in
// percent ("19.9 / 5.9") with SPL in actions as the paper's authors count it; metric SPL
// (Habitat's) in a table of its own, labelled so. With several training seeds per agent, mean ±
// standard deviation. The semantic suite is tabled as the paper does: success rate only, SPL
// apart. Written as Markdown, HTML (the report), LaTeX (table.tex, for papers) and CSV (for
// scripts). What scripts read (scores.json, table.csv) holds fractions in [0, 1], never percent.

#include <map>
#include <string>
#include <vector>

#include "benchmark/metrics.h"
#include "core/json_io.h"

namespace mjnav::results {

/// Scores of one agent: per training seed (run), per group.
struct AgentScores {
  std::string agent;
  std::vector<std::map<std::string, benchmark::Scores>> runs;
};

/// Mean and sample standard deviation of the values that are not NaN (an undefined ratio of one
/// run is left out); NaN for both when none is left.
struct MeanStd {
  double mean = 0, std = 0;
  int n = 0;  ///< values used
};
MeanStd MeanAndStd(std::vector<double> values);

/// A table cell: "-" for a NaN mean, "12.3 ± 1.1" for several seeds, else "12.3".
std::string FormatMeanStd(const MeanStd& m, bool several_seeds);

/// A row's name: DisplayName, then " (N seeds)" for several runs.
std::string RowName(const std::string& agent, size_t runs);

/// Scores per group of a set of episodes, plus "Average" over all of them.
std::map<std::string, benchmark::Scores> ScoreByGroup(const std::vector<benchmark::EpisodeResult>& episodes);

/// A table as text cells, before it is written in one format or another.
struct TextTable {
  std::string caption;
  std::vector<std::string> header;             ///< "" over the agents' column, then groups, "Avg."
  std::vector<std::vector<std::string>> rows;  ///< agent, then one cell per column
  std::string note;                            ///< what the cells are
};

/// The two SPLs: in actions (the NeoNav authors' code) and metric (Habitat's).
enum class SplKind { kActions, kMetric };

/// What a table's note says an SPL is: its L and P, and where the oracle scores 100.
const char* SplDefinition(SplKind kind);

/// The units of scores.json and table.csv, as scores.json states them.
inline constexpr const char* kScoreUnits = "sr, spl_actions, spl_metric, stop_precision, stop_recall: fractions in [0, 1]";

/// The tables of one bench run: "SR / SPL in actions" and "metric SPL"; for the semantic suite
/// three (SR, SPL in actions, metric SPL).
std::vector<TextTable> PaperTables(const std::vector<AgentScores>& agents,
                                   const std::vector<std::string>& groups, const std::string& caption,
                                   bool semantic);

/// How each agent stops (suites with stop on): per agent, the share of episodes ended by stop,
/// the stop precision (stops inside the goal region / stops) and recall (stops inside / episodes
/// that reached the region), over all groups; mean \u00b1 std over seeds, "-" where undefined.
TextTable StopTable(const std::vector<AgentScores>& agents, const std::string& caption);

/// Every run's scores per group, as JSON for scripts and `mjnav study`: {"groups": [...],
/// "agents": [{"agent", "runs": [{"GROUP": {"sr", "spl_actions", "spl_metric", "collisions",
/// "length", "episodes", "stops", "reached", "stop_precision", "stop_recall"}}]}], "units"}
/// with SR and SPL as fractions, null where a ratio is undefined.
Json ScoresJson(const std::vector<AgentScores>& agents, const std::vector<std::string>& groups);

/// The row name a table shows for an agent ("random" -> "Random Walk").
std::string DisplayName(const std::string& agent);

std::string MarkdownTables(const std::vector<TextTable>& tables);
/// <table> elements with captions; text escaped.
std::string HtmlTables(const std::vector<TextTable>& tables);
/// A LaTeX fragment (booktabs: \toprule, \midrule, \bottomrule) of `table` environments.
std::string LatexTables(const std::vector<TextTable>& tables);
/// One line per agent and column, every metric, means and standard deviations; rates as
/// fractions in [0, 1], the unit in each column's name.
std::string CsvTable(const std::vector<AgentScores>& agents, const std::vector<std::string>& groups);

}  // namespace mjnav::results
