#include "core/shard.h"

#include <sstream>

#include "core/error.h"

namespace mjnav {
namespace {

/// A Slurm array variable: a whole number from 0.
long long ReadCount(const Environment& env, const std::string& name) {
  return EnvironmentNumber(env, name, 0, 100000000);
}

}  // namespace

std::vector<size_t> Shard::Positions(size_t n) const {
  std::vector<size_t> mine;
  for (size_t k = size_t(index); k < n; k += size_t(count)) mine.push_back(k);
  return mine;
}

Shard ParseShard(const std::string& text, const std::string& flag) {
  long long i = -1, n = -1;
  char slash = 0;
  std::string rest;
  std::istringstream in(text);
  in >> i >> slash >> n;
  const bool read = !in.fail() && slash == '/' && !(in >> rest);
  MJNAV_CHECK(read && n >= 1 && n <= 1000000 && i >= 0 && i < n,
              flag << " " << text << ": expected I/N with N >= 1 and 0 <= I < N, e.g. 0/4"
                   << (read && n == 0 ? " (N = 0 shards would do nothing)" : "")
                   << (read && n >= 1 && i >= n ? " (I is 0-based: the last of " + std::to_string(n) + " is " +
                                                      std::to_string(n - 1) + ")" : ""));
  return {int(i), int(n), flag};
}

Environment SlurmArrayEnvironment() {
  return ReadEnvironment({"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_MAX",
                          "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_STEP"});
}

Shard ResolveShard(const std::string& text, const Environment& env, const std::string& flag) {
  if (!text.empty()) return ParseShard(text, flag);
  if (!env.count("SLURM_ARRAY_TASK_ID")) return {};
  const long long id = ReadCount(env, "SLURM_ARRAY_TASK_ID");
  MJNAV_CHECK(env.count("SLURM_ARRAY_TASK_MIN") && (env.count("SLURM_ARRAY_TASK_MAX") || env.count("SLURM_ARRAY_TASK_COUNT")),
              "SLURM_ARRAY_TASK_ID=" << id << " without SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_MAX or _COUNT: "
                                     << "give " << flag << " I/N");
  const long long min = ReadCount(env, "SLURM_ARRAY_TASK_MIN");
  const long long step = env.count("SLURM_ARRAY_TASK_STEP") ? ReadCount(env, "SLURM_ARRAY_TASK_STEP") : 1;
  MJNAV_CHECK(step >= 1, "SLURM_ARRAY_TASK_STEP=0: expected a step of at least 1");
  MJNAV_CHECK(id >= min && (id - min) % step == 0,
              "SLURM_ARRAY_TASK_ID=" << id << ": not on the array's range from SLURM_ARRAY_TASK_MIN=" << min
                                     << " in steps of " << step);
  long long count = -1;
  if (env.count("SLURM_ARRAY_TASK_MAX")) {
    const long long max = ReadCount(env, "SLURM_ARRAY_TASK_MAX");
    MJNAV_CHECK(max >= id, "SLURM_ARRAY_TASK_ID=" << id << ": above SLURM_ARRAY_TASK_MAX=" << max);
    count = (max - min) / step + 1;
  }
  if (env.count("SLURM_ARRAY_TASK_COUNT")) {
    const long long given = ReadCount(env, "SLURM_ARRAY_TASK_COUNT");
    // An index list with gaps (--array=1,4,9) gives tasks no place 0..N-1 to take.
    MJNAV_CHECK(count < 0 || given == count,
                "SLURM_ARRAY_TASK_COUNT=" << given << ": the array's range " << min << "-" << env.at("SLURM_ARRAY_TASK_MAX")
                                          << " holds " << count << " tasks, so its indices have gaps; submit a "
                                          << "range (--array=0-" << given - 1 << ") or give " << flag << " I/N");
    count = given;
  }
  const long long index = (id - min) / step;
  MJNAV_CHECK(count >= 1 && index < count,
              "SLURM_ARRAY_TASK_ID=" << id << ": task " << index << " of an array of " << count << " tasks");
  return {int(index), int(count), "SLURM_ARRAY_TASK_ID"};
}

}  // namespace mjnav
