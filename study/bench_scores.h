#pragma once
// The scores of a study's bench jobs as its tables and claims read them: each bench's
// scores.json, per agent, group and training seed, with each agent's role from the registry
// (through the study's agent).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "study/study_plan.h"
#include "study/study_spec.h"

namespace mjnav::study {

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

/// One bench job's scores.json.
struct BenchResult {
  BenchJob job;
  std::string dir;  // the bench folder, relative to the study folder
  std::vector<std::string> groups;  // "Average" last
  std::vector<AgentResult> agents;
};

/// Reads `b`'s scores.json in `study_dir`; fails naming the file when it does not list the
/// bench's agents (spec's names, in their order).
BenchResult ReadBench(const std::filesystem::path& study_dir, const Plan& plan, const BenchJob& b, const StudySpec& spec);

/// "1 house", "3 houses".
std::string Houses(int n);

}  // namespace mjnav::study
