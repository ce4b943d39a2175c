// mjnav bench merge: the shard folders of one `mjnav bench --shard I/N` run joined into the
// results folder an unsharded run writes (results/bench_merge.h).

#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/validators.h"
#include "results/bench_merge.h"

namespace mjnav::cli {

void SetupBenchMergeCommand(CLI::App& bench) {
  auto f = std::make_shared<results::BenchMergeOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "merge", "Join the shard folders of one `mjnav bench --shard I/N` run (all N of them) into the results\n"
               "folder an unsharded run writes, byte for byte");
  cmd->add_option("SHARD_DIR", f->shards, "the shards' --out folders, in any order")->required();
  cmd->add_option("--out", f->out, "results folder (refused when it holds anything, unless --force)")->required();
  AddForceFlag(*cmd, f->force, "an earlier bench's files in --out");
  cmd->callback([f, cmd] {
    f->command = CommandLineOf(*cmd);
    const results::BenchMergeReport r = results::MergeBenchShards(*f);
    std::printf("%s", r.table_md.c_str());
    std::printf("merged %d shards into %s/: the files of one unsharded bench\n", r.shards, f->out.c_str());
  });
}

}  // namespace mjnav::cli
