#include "core/ranks.h"

#include "core/error.h"

namespace mjnav {

Environment RankEnvironment() {
  return ReadEnvironment({"RANK", "WORLD_SIZE", "MASTER_ADDR", "MASTER_PORT", "SLURM_PROCID", "SLURM_NTASKS",
                          "SLURM_STEP_NODELIST", "SLURM_JOB_NODELIST", "SLURM_JOB_ID", "SLURM_STEP_ID"});
}

std::string FirstSlurmHost(const std::string& nodelist) {
  // The first entry: up to a comma outside brackets.
  std::string first;
  int depth = 0;
  for (char c : nodelist) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth == 0) break;
    first += c;
  }
  const size_t open = first.find('[');
  if (open == std::string::npos) return first;
  const size_t close = first.find(']', open);
  MJNAV_CHECK(close != std::string::npos, "node list " << nodelist << ": unclosed '['");
  // The first number (or range start) inside the brackets, zero padding kept.
  std::string inside = first.substr(open + 1, close - open - 1);
  const size_t end = inside.find_first_of(",-");
  const std::string start = inside.substr(0, end);
  MJNAV_CHECK(!start.empty(), "node list " << nodelist << ": empty range");
  return first.substr(0, open) + start + first.substr(close + 1);
}

RankInfo ResolveRanks(const Environment& env) {
  RankInfo info;
  const bool torch_vars = env.count("RANK") || env.count("WORLD_SIZE");
  if (torch_vars) {
    MJNAV_CHECK(env.count("RANK") && env.count("WORLD_SIZE"),
                (env.count("RANK") ? "RANK" : "WORLD_SIZE") << " is set without " << (env.count("RANK") ? "WORLD_SIZE" : "RANK")
                                                            << ": give both (or neither) for data-parallel training");
    info.world = int(EnvironmentNumber(env, "WORLD_SIZE", 1, 4096));
    info.rank = int(EnvironmentNumber(env, "RANK", 0, 4095));
    MJNAV_CHECK(info.rank < info.world,
                "RANK=" << info.rank << ": not a rank of WORLD_SIZE=" << info.world << " (ranks are 0 to " << info.world - 1 << ")");
    info.source = "RANK/WORLD_SIZE";
  } else if (env.count("SLURM_PROCID") && env.count("SLURM_NTASKS")) {
    info.world = int(EnvironmentNumber(env, "SLURM_NTASKS", 1, 4096));
    info.rank = int(EnvironmentNumber(env, "SLURM_PROCID", 0, 4095));
    MJNAV_CHECK(info.rank < info.world, "SLURM_PROCID=" << info.rank << ": not a task of SLURM_NTASKS=" << info.world);
    info.source = "SLURM_PROCID/SLURM_NTASKS";
    for (const char* list : {"SLURM_STEP_NODELIST", "SLURM_JOB_NODELIST"})
      if (env.count(list)) {
        info.master_addr = FirstSlurmHost(env.at(list));
        break;
      }
    // One port per job step, so steps sharing a node do not meet each other's rank 0.
    if (env.count("SLURM_JOB_ID")) {
      const long long job = EnvironmentNumber(env, "SLURM_JOB_ID", 0, 1LL << 40);
      const long long step = env.count("SLURM_STEP_ID") ? EnvironmentNumber(env, "SLURM_STEP_ID", 0, 1LL << 33) : 0;
      info.master_port = int(20000 + (job * 16 + step) % 40000);
    }
  }
  if (env.count("MASTER_ADDR")) {
    info.master_addr = env.at("MASTER_ADDR");
    MJNAV_CHECK(!info.master_addr.empty(), "MASTER_ADDR is empty: give rank 0's host name or address");
  }
  if (env.count("MASTER_PORT")) info.master_port = int(EnvironmentNumber(env, "MASTER_PORT", 1, 65535));
  return info;
}

}  // namespace mjnav
