#pragma once
// `mjnav bench merge`: the N shard folders of one `bench --shard I/N` run joined into exactly the
// files an unsharded run writes (byte for byte but run_info.json, which lists the shards).
// Missing or repeated shards, shards of another bench (software, settings, tasks, scenes, agents
// or weights) and episodes their actions do not give are refused, naming which
// (docs/SCALING.md).

#include <string>
#include <vector>

namespace mjnav::results {

struct BenchMergeOptions {
  std::vector<std::string> shards;  ///< the shards' --out folders, in any order
  std::string out;                  ///< the results folder
  std::string command;              ///< as typed, for run_info.json
  bool force = false;               ///< replace an earlier bench's files in `out`
};

struct BenchMergeReport {
  std::string table_md;  ///< table.md's text
  int shards = 0;
};

BenchMergeReport MergeBenchShards(const BenchMergeOptions& options);

}  // namespace mjnav::results
