#pragma once
// The NeoNav paper's own numbers (AVD; Wu et al. 2020, tables 2, 3, 5, 6, 8 and 9 of the LaTeX
// source in shared/paper), to print beside a study's rows: success rate / SPL in %, mean ± std
// over five trainings where the paper gives one. The cross-target results are a figure in the
// paper, without numbers.

#include <map>
#include <utility>
#include <string>
#include <vector>

namespace mjnav::study {

struct PaperTable {
  std::string source;                ///< "Table 2 (tab:diffscene)"
  std::vector<std::string> columns;  ///< as the paper names them, "Avg." last
  std::map<std::string, std::vector<std::string>> rows;  ///< paper row name -> cells
  std::vector<std::string> order;                        ///< the row names as the paper lists them

  void Add(const std::string& row, std::vector<std::string> cells) {
    rows[row] = std::move(cells);
    order.push_back(row);
  }
};

/// The paper's table for a suite and stop ("cross-scene", "on"), or for "data-efficiency";
/// nullptr where the paper has none.
const PaperTable* PaperTableFor(const std::string& suite, const std::string& stop);

/// The paper's row name for one of our agents' table names: "NeoNav (cpu)" -> "Ours",
/// "NeoNav-NoGen (cpu)" -> "Ours-NoGen", "NeoNav (RGB, cpu)" -> "Ours (RGB)",
/// "TD-A3C (cpu)" -> "TD-A3C", "NeoNav-Semantic (cpu)" -> "Ours (Depth)",
/// "TD-Semantic (masks, cpu)" -> "TD-Semantic (Object)"; "" for none (the oracle).
std::string PaperRowName(const std::string& agent);

}  // namespace mjnav::study
