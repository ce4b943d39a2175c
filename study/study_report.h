#pragma once
// What a finished study writes from its bench jobs' scores.json: tables.md (the paper's tables
// with our rows, each followed by the paper's own numbers for that row, and the stop precision
// and recall), summary.json (every suite, stop, split and agent: SR and SPL mean and std over
// seeds, stop precision and recall), the paper's claims tested on our numbers, and study.md,
// the page that gathers them with the curves (copied into figures/), the command, the machine
// and the wall time, and report.html (mjnav report of every bench). tables.md and summary.json depend only on the jobs' results: a rerun with
// the same seeds gives the same bytes.

#include <filesystem>
#include <string>

#include "study/study_plan.h"
#include "study/study_spec.h"

namespace mjnav::study {

struct StudyRunInfo {
  std::string command;   ///< as typed
  double job_s = 0;      ///< seconds every job took when it ran, summed
  double session_s = 0;  ///< seconds this invocation took
  int reused = 0;        ///< jobs found done
};

void WriteStudyReport(const StudySpec& spec, const Plan& plan, const std::filesystem::path& study_dir,
                      const StudyRunInfo& info);

}  // namespace mjnav::study
