#pragma once
// mjnav study --slurm: the jobs of a study that are not done, as Slurm array jobs. Jobs are
// grouped by dependency level and kind (generate, render, the splits, the trainings, the
// benches); each group is one array job, one task per study job (`mjnav study --only-job KEY`),
// submitted after the groups it reads (afterok); a last job writes the report once every group
// is done. The scripts are written to <study>/slurm/ first: submit.sh submits them all, and can
// be read, edited and run by hand (docs/SCALING.md).

#include <filesystem>
#include <string>
#include <vector>

#include "study/study_plan.h"

namespace mjnav::study {

struct SlurmGroup {
  std::string name;        ///< "03-train": its place in submission order and its kind
  std::vector<int> jobs;   ///< plan indices, array task k runs jobs[k]
  std::vector<int> after;  ///< the groups (indices) holding the jobs it reads
};

/// The jobs not done (`done[i]` false), grouped: a job's level is 0 when every job it reads is
/// done, else one more than the deepest of those; a group is one kind at one level.
std::vector<SlurmGroup> GroupForSlurm(const Plan& plan, const std::vector<bool>& done);

struct SlurmOptions {
  std::filesystem::path study_dir;  ///< absolute
  std::string study_file;           ///< absolute
  std::string executable;           ///< the mjnav the jobs run
  std::string study_name;           ///< in the Slurm job names: mjnav-<study>-<group>
  std::vector<std::string> sbatch;        ///< extra sbatch options for every job
  std::vector<std::string> sbatch_train;  ///< and for the training jobs, after those
};

/// Writes <study>/slurm/: one script per group, report.sh and submit.sh; returns submit.sh.
std::filesystem::path WriteSlurmScripts(const Plan& plan, const std::vector<SlurmGroup>& groups,
                                        const SlurmOptions& options);

/// Refuses when jobs that an earlier submission of this study folder made are still queued or
/// running (squeue), so the same job is never run twice at once.
void CheckNoneQueued(const std::filesystem::path& study_dir);

struct SlurmJob {
  std::string id;     ///< Slurm's job id
  std::string group;  ///< the group's name, or "report"
};

/// Runs submit.sh and records the job ids in <study>/slurm/submitted.json (also those of a
/// submission that failed part way, named in the error).
std::vector<SlurmJob> Submit(const std::filesystem::path& study_dir, const std::filesystem::path& submit_sh);

}  // namespace mjnav::study
