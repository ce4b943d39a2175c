#pragma once
// Runs a study's jobs: each `mjnav` job as a child process of this executable in the study
// folder, at most `parallel` at a time, a job only once the jobs it reads are done. A job is done
// when its folder holds job.json with its key (written atomically after the command exited 0),
// so a study killed at any point (kill -9 included) resumes with nothing redone that finished:
// an interrupted training continues from its last checkpoint (--resume), any other interrupted
// job starts again. Progress: jobs done / total, time spent and an estimate of the time left,
// the running job's own progress bar below it (one job at a time).

#include <filesystem>
#include <string>

#include "study/study_plan.h"

namespace mjnav::study {

struct RunOptions {
  std::filesystem::path study_dir;
  std::string executable;  ///< the mjnav binary the jobs run
  int parallel = 1;        ///< --jobs
  bool resume = false;     ///< continue interrupted jobs instead of starting them again
};

struct RunSummary {
  int ran = 0;       ///< jobs run now
  int reused = 0;    ///< jobs already done
  double wall_s = 0; ///< seconds the jobs run now took, together
  double job_s = 0;  ///< seconds every job of the study took when it ran (job.json), summed
};

/// Whether `job` is done in `study_dir` (job.json with its key).
bool JobDone(const std::filesystem::path& study_dir, const Job& job);

/// Runs what is not done; fails naming the job and its log when one fails.
RunSummary RunJobs(const Plan& plan, const RunOptions& options);

}  // namespace mjnav::study
