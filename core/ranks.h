#pragma once
// Which rank of a data-parallel group this process is (docs/SCALING.md): torch.distributed's
// variables (RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT), or under `srun` Slurm's (SLURM_PROCID,
// SLURM_NTASKS, the first host of SLURM_STEP_NODELIST or SLURM_JOB_NODELIST). No torch here.

#include <string>

#include "core/environment.h"

namespace mjnav {

struct RankInfo {
  int rank = 0;
  int world = 1;
  std::string master_addr = "127.0.0.1";
  int master_port = 29500;
  std::string source = "none";  ///< "RANK/WORLD_SIZE", "SLURM_PROCID/SLURM_NTASKS" or "none"

  bool Distributed() const { return world > 1; }
};

/// The variables RankInfo reads, as far as they are set.
Environment RankEnvironment();

/// RANK/WORLD_SIZE first, then SLURM_PROCID/SLURM_NTASKS, else one rank of one. MASTER_ADDR and
/// MASTER_PORT override what Slurm's variables give (the node list's first host; a port from
/// the job and step ids). Inconsistent or malformed values fail naming the variable.
RankInfo ResolveRanks(const Environment& env);

/// The first host of a Slurm node list: "node[03-05,9],gpu1" gives "node03".
std::string FirstSlurmHost(const std::string& nodelist);

}  // namespace mjnav
