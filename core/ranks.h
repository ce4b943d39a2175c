#pragma once
// Which rank of a data-parallel group this process is (docs/SCALING.md): torch.distributed's
// variables (RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT), or under `srun` Slurm's (SLURM_PROCID,
// SLURM_NTASKS, the first host of SLURM_STEP_NODELIST or SLURM_JOB_NODELIST). No torch here.

#include <functional>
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

/// Where the ranks' shared secret comes from (core/rank_store.h): MJNAV_DIST_SECRET (at least
/// 16 bytes), else the file MJNAV_DIST_SECRET_FILE names, else the user's own
/// $XDG_CONFIG_HOME/mjnav/ranks.secret (~/.config/mjnav/ranks.secret), which rank 0 (`leader`)
/// creates once with 32 random bytes in hex, readable by its owner only, and the other ranks
/// read from the home folder the nodes share. The function returned reads the secret (again on
/// each call: a rank may look before rank 0 has created it); a bad variable or file fails
/// naming it.
std::function<std::string()> RankSecretSource(const Environment& env, bool leader);

/// The variables RankSecretSource reads.
Environment RankSecretEnvironment();

/// What a rank says of itself when it joins a group: its world size, software and the run's
/// configuration, which every rank checks against its own.
struct JoinRecord {
  int world = 1;
  std::string software_version;
  std::string config;  ///< JSON text of the run's options
};

/// The record as a rank sends it (JSON).
std::string JoinRecordText(const JoinRecord& record);

/// Reads a peer's record like a file: at most 1 MiB, typed and named ("SOURCE: world: ...").
JoinRecord ReadJoinRecord(const std::string& raw, const std::string& source);

/// The first host of a Slurm node list: "node[03-05,9],gpu1" gives "node03".
std::string FirstSlurmHost(const std::string& nodelist);

}  // namespace mjnav
