#!/usr/bin/env python3
"""Sharded bench without a cluster: `mjnav bench --shard I/N` (and the same shard taken from
Slurm's array variables) merged with `mjnav bench merge` gives the files of one unsharded run
byte for byte (results.json, scores.json, tasks.json, the tables, curves and maps), with a
stochastic agent (random), the oracle and a trained NeoNav; sharded generate and render give
the unsharded bytes; bad shards and merges are refused with one line naming the problem, and
write nothing.

usage: bench_shards.py MJNAV OUT_DIR"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scaleout_fixtures import check_refused, compare_trees, fail, make_fixtures, mjnav_run  # noqa: E402


def refused(mjnav, name, args, pattern, out, env=None):
    p = subprocess.run([mjnav] + args, capture_output=True, text=True, env=env)
    check_refused(name, [(p.returncode, p.stdout, p.stderr)], pattern, out)


def main():
    mjnav, out = sys.argv[1:3]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    fx = make_fixtures(mjnav, out)

    # Sharded generate and render: the same bytes as one process.
    for i in range(3):
        mjnav_run(mjnav, fx.generate_args(os.path.join(out, "gen_shards")) + ["--shard", f"{i}/3"])
    compare_trees(fx.scenes, os.path.join(out, "gen_shards"))
    for i in range(2):
        mjnav_run(mjnav, ["render"] + fx.scene_dirs + ["--out", os.path.join(out, "data_shards"), "--size", "64",
                                                       "--jobs", "1", "--shard", f"{i}/2"])
    compare_trees(fx.data, os.path.join(out, "data_shards"))
    print("ok: generate and render in shards (3 and 2) give the unsharded bytes")

    bench = fx.bench_args()
    full = os.path.join(out, "bench_full")
    mjnav_run(mjnav, bench + ["--out", full])
    shards = []
    for i in range(3):
        shards.append(os.path.join(out, f"shard_{i}"))
        env = None
        if i == 2:  # the last one as a Slurm array task would run it: --array=4-6, task 6
            env = dict(os.environ, SLURM_ARRAY_TASK_ID="6", SLURM_ARRAY_TASK_MIN="4", SLURM_ARRAY_TASK_MAX="6",
                       SLURM_ARRAY_TASK_COUNT="3")
        mjnav_run(mjnav, bench + ["--out", shards[-1]] + ([] if env else ["--shard", f"{i}/3"]), env=env)
        if os.path.exists(os.path.join(shards[-1], "results.json")):
            fail(f"shard {i} wrote results.json (only the merge may)")
    merged = os.path.join(out, "bench_merged")
    mjnav_run(mjnav, ["bench", "merge", shards[2], shards[0], shards[1], "--out", merged])
    compare_trees(full, merged, ignore=("run_info.json",))
    print("ok: 3 shards (one from SLURM_ARRAY_TASK_ID) merged equal the unsharded bench byte for byte")

    # Refusals, each one line, nothing written.
    bad = os.path.join(out, "bad")
    refused(mjnav, "shard_past_end", bench + ["--shard", "3/3", "--out", bad], "--shard 3/3", bad)
    refused(mjnav, "zero_shards", bench + ["--shard", "0/0", "--out", bad], "N = 0", bad)
    gaps = dict(os.environ, SLURM_ARRAY_TASK_ID="4", SLURM_ARRAY_TASK_MIN="1", SLURM_ARRAY_TASK_MAX="9",
                SLURM_ARRAY_TASK_COUNT="3")
    refused(mjnav, "array_with_gaps", bench + ["--out", bad], "SLURM_ARRAY_TASK_COUNT=3", bad, env=gaps)
    refused(mjnav, "merge_missing_shard", ["bench", "merge", shards[0], shards[2], "--out", bad],
            "shard 1/3 missing", bad)
    refused(mjnav, "merge_shard_twice", ["bench", "merge", shards[0], shards[1], shards[1], "--out", bad],
            "is shard 1/3, and so is", bad)
    other = os.path.join(out, "other_seed_1")
    mjnav_run(mjnav, bench + ["--seed", "1", "--shard", "1/3", "--out", other])
    refused(mjnav, "merge_other_run", ["bench", "merge", shards[0], other, shards[2], "--out", bad],
            "seed: 1 here, 0 there", bad)
    other = os.path.join(out, "other_agents")
    mjnav_run(mjnav, fx.bench_args(agents=["random"]) + ["--shard", "1/3", "--out", other])
    refused(mjnav, "merge_other_agents", ["bench", "merge", shards[0], other, shards[2], "--out", bad],
            "agents differs", bad)
    other = os.path.join(out, "other_count")
    mjnav_run(mjnav, bench + ["--shard", "1/2", "--out", other])
    refused(mjnav, "merge_other_count", ["bench", "merge", shards[0], other, "--out", bad], "shard.count", bad)
    refused(mjnav, "merge_unsharded", ["bench", "merge", full, "--out", bad], "finished unsharded bench", bad)
    edited = os.path.join(out, "edited")
    shutil.copytree(shards[1], edited)
    with open(os.path.join(edited, "tasks.json"), "a") as f:
        f.write(" ")
    refused(mjnav, "merge_changed_tasks", ["bench", "merge", shards[0], edited, shards[2], "--out", bad],
            "tasks_hash: does not match", bad)
    refused(mjnav, "merge_into_shard", ["bench", "merge", shards[0], shards[1], shards[2], "--out", shards[0]],
            "overlaps the shard folder", None)


if __name__ == "__main__":
    main()
