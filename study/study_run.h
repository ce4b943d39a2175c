#pragma once
// Running a study (mjnav study): plans every job of a study file, runs what is not done (all of
// it, a shard of the plan, or one job) and writes the report; or submits the jobs to Slurm.

#include <string>
#include <vector>

#include "agent/agent_registry.h"

namespace mjnav::study {

struct StudyRunOptions {
  std::string file;     ///< the study file
  std::string out;      ///< the study folder ("" only with dry_run and not slurm)
  std::string command;  ///< the command line, for the report
  int jobs = 1;         ///< jobs run at the same time
  bool resume = false, dry_run = false;
  std::string shard;     ///< "I/N"; "": from a Slurm array, else the whole study
  std::string only_job;  ///< a job's number in --dry-run's list, or its key
  bool slurm = false;
  std::string sbatch, sbatch_train;  ///< extra sbatch options, as shell words
  std::string executable;            ///< the mjnav executable the jobs run
  std::vector<agent::AgentEntry> agents;  ///< the registry's rows (agent::Agents())
};

void RunStudy(const StudyRunOptions& options);

}  // namespace mjnav::study
