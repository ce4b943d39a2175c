#pragma once
// Runs a study's jobs: each `mjnav` job as a child process of this executable in the study
// folder, at most `parallel` at a time, a job only once the jobs it reads are done. A job is done
// when its folder holds job.json with its key (written atomically after the command exited 0),
// so a study killed at any point (kill -9 included) resumes with nothing redone that finished:
// an interrupted training continues from its last checkpoint (--resume), any other interrupted
// job starts again. Progress: jobs done / total, time spent and an estimate of the time left,
// the running job's own progress bar below it (one job at a time).
//
// A study can be split between processes that share the study folder (`mjnav study --shard`,
// `--only-job`, or the array jobs of `--slurm`): each runs the jobs it is given and waits for the
// ones it reads that another process runs (their job.json appears). A job that fails leaves
// failed.json in its folder, so the processes waiting for it stop too instead of waiting forever.

#include <filesystem>
#include <string>
#include <vector>

#include "study/study_plan.h"

namespace mjnav::study {

struct RunOptions {
  std::filesystem::path study_dir;
  std::string executable;  ///< the mjnav binary the jobs run
  int parallel = 1;        ///< --jobs
  bool resume = false;     ///< continue interrupted jobs instead of starting them again
  /// The jobs this process runs (empty: all); those of others that a job of ours reads are
  /// waited for.
  std::vector<bool> mine;
  /// Wait until every job of the plan is done, ours or not (the shard that writes the report).
  bool wait_for_all = false;
  std::string shard_name;  ///< "shard 1/4", in failed.json and in messages; "" when whole
};

struct RunSummary {
  int ran = 0;       ///< jobs run now
  int reused = 0;    ///< jobs already done
  double wall_s = 0; ///< seconds the jobs run now took, together
  double job_s = 0;  ///< seconds every job of the study took when it ran (job.json), summed
};

/// Creates `study_dir`/jobs/ and checks that neither it nor any job folder of the plan is a
/// symbolic link (or a file): a study writes, and with a job run again removes, only inside
/// its own folder, never through a link out of it.
void CheckStudyFolder(const std::filesystem::path& study_dir, const Plan& plan);

/// Whether `job` is done in `study_dir` (job.json with its key).
bool JobDone(const std::filesystem::path& study_dir, const Job& job);

/// Runs what is not done (of `options.mine`); fails naming the job and its log when one fails,
/// here or in another process.
RunSummary RunJobs(const Plan& plan, const RunOptions& options);

}  // namespace mjnav::study
