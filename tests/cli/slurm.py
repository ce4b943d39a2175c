#!/usr/bin/env python3
"""mjnav on a real single-node Slurm cluster (tests/cli/slurm_cluster.py), submitted the way
docs/SCALING.md tells users to:

- `sbatch --array=0-3` of `mjnav scenes generate` and of `mjnav render` (each task takes its
  shard from SLURM_ARRAY_TASK_ID): the scene folders and datasets equal one process's byte for byte;
- `srun -n 2 mjnav train` (ranks from SLURM_PROCID/SLURM_NTASKS and the node list) ends with the
  weights of one rank within float tolerance;
- `sbatch --array=0-1` of `mjnav bench` and a job that depends on it (afterok) running
  `mjnav bench merge`: the results equal the unsharded bench byte for byte;
- `mjnav study studies/tiny.json --slurm`: its jobs as array jobs with dependencies and a report
  job; a second submission while they are queued is refused; the tables and summary equal a
  local study's byte for byte, and every job ran once.
Stops exactly the daemons it started. Needs root; exits 77 (skipped) otherwise.

usage: slurm.py MJNAV OUT_DIR"""
import json
import os
import shutil
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scaleout_fixtures import compare_trees, fail, make_fixtures, mjnav_run, weights_close  # noqa: E402
from slurm_cluster import SingleNodeSlurm, available  # noqa: E402

SKIP = 77


def script(path, lines):
    with open(path, "w") as f:
        f.write("#!/bin/bash\nset -euo pipefail\n" + "\n".join(lines) + "\n")
    os.chmod(path, 0o755)
    return path


def check_done(slurm, states, what):
    for job, (state, code) in states.items():
        if state != "COMPLETED" or code != "0:0":
            logs = ""
            for f in sorted(os.listdir(slurm.path("jobs"))):
                logs += f"--- {f}\n" + open(os.path.join(slurm.path("jobs"), f)).read()[-1500:]
            fail(f"{what}: job {job} ended {state} {code}\n{logs}\n{slurm.log_tail()}")


def main():
    mjnav, out = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    why = available()
    if why:
        print("skipped: " + why)
        sys.exit(SKIP)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    fx = make_fixtures(mjnav, out)
    mjnav_run(mjnav, fx.stage2_args(os.path.join(out, "one_rank")))
    W = lambda *p: os.path.join(out, *p)  # noqa: E731
    t0 = time.time()
    with SingleNodeSlurm(W("cluster")) as slurm:
        print(f"ok: a single-node Slurm ({slurm.host}, {slurm.cpus} CPUs) started in {time.time() - t0:.1f} s")
        logs = slurm.path("jobs", "%x_%A_%a.out")

        # Generate and render as array jobs, then as one process (the fixtures).
        t0 = time.time()
        gen = script(W("generate.sh"), [" ".join([mjnav] + fx.generate_args(W("gen_array")))])
        job = slurm.sbatch(["--array=0-3", "--job-name=generate", "-o", logs, gen])
        check_done(slurm, slurm.wait([job]), "generate array")
        compare_trees(fx.scenes, W("gen_array"))
        render = script(W("render.sh"), [" ".join([mjnav, "render"] + fx.scene_dirs +
                                                  ["--out", W("data_array"), "--size", "64", "--jobs", "1"])])
        job = slurm.sbatch(["--array=0-3", "--job-name=render", "-o", logs, render])
        check_done(slurm, slurm.wait([job]), "render array")
        compare_trees(fx.data, W("data_array"))
        print(f"ok: sbatch --array=0-3 generate and render equal one process byte for byte ({time.time() - t0:.1f} s)")

        # srun -n 2: two ranks of one training.
        t0 = time.time()
        p = slurm.run(["srun", "-n", "2", "-o", slurm.path("jobs", "train_%t.out"), mjnav] +
                      fx.stage2_args(W("two_ranks"), "--dist-timeout", "60"),
                      capture_output=True, text=True, timeout=600)
        if p.returncode != 0:
            logs_text = "".join(open(slurm.path("jobs", f)).read()[-1500:] for f in os.listdir(slurm.path("jobs"))
                                if f.startswith("train_"))
            fail(f"srun -n 2 mjnav train: exit {p.returncode}\n{p.stderr}\n{logs_text}")
        rank1 = open(slurm.path("jobs", "train_1.out")).read()
        if "rank 1 of 2: joined the group" not in rank1 or "SLURM_PROCID/SLURM_NTASKS" not in rank1:
            fail(f"srun's second task did not train as rank 1 of 2:\n{rank1[-1500:]}")
        worst, name = weights_close(W("one_rank", "checkpoint.pt"), W("two_ranks", "checkpoint.pt"))
        print(f"ok: srun -n 2 mjnav train equals one rank (largest relative weight difference {worst:.2g}, "
              f"{name}; {time.time() - t0:.1f} s)")

        # A sharded bench and its merge, chained by a dependency.
        t0 = time.time()
        full = W("bench_full")
        mjnav_run(mjnav, fx.bench_args() + ["--out", full])
        shard = script(W("bench.sh"), [" ".join([mjnav] + fx.bench_args() +
                                                ["--out", W("bench_shards") + "/$SLURM_ARRAY_TASK_ID"])])
        job = slurm.sbatch(["--array=0-1", "--job-name=bench", "-o", logs, shard])
        merge = script(W("merge.sh"), [" ".join([mjnav, "bench", "merge", W("bench_shards", "0"),
                                                 W("bench_shards", "1"), "--out", W("bench_merged")])])
        after = slurm.sbatch(["--dependency=afterok:" + job, "--job-name=merge", "-o", slurm.path("jobs", "merge.out"),
                              merge])
        check_done(slurm, slurm.wait([job, after]), "bench array and merge")
        compare_trees(full, W("bench_merged"), ignore=("run_info.json",))
        print(f"ok: sbatch --array=0-1 bench, then merge (afterok), equals the unsharded bench byte for byte "
              f"({time.time() - t0:.1f} s)")

        # A whole study submitted by mjnav study --slurm, against the same study run locally.
        t0 = time.time()
        study = W("tiny.json")
        shutil.copy(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "studies", "tiny.json"), study)
        mjnav_run(mjnav, ["study", study, "--out", W("study_local")])
        local_s = time.time() - t0
        t0 = time.time()
        submit = [mjnav, "study", study, "--out", W("study_slurm"), "--slurm", "--sbatch", "--time=30:00"]
        p = slurm.run(submit, capture_output=True, text=True)
        if p.returncode != 0:
            fail(f"mjnav study --slurm: exit {p.returncode}\n{p.stdout}\n{p.stderr}")
        ids = [line.split()[-1] for line in p.stdout.splitlines() if line.startswith("submitted ")]
        if len(ids) < 3 or "as Slurm job" not in p.stdout:
            fail(f"mjnav study --slurm submitted {ids}:\n{p.stdout}")
        again = slurm.run(submit, capture_output=True, text=True)
        if again.returncode == 0 or "still queued or running" not in again.stderr:
            fail(f"a second --slurm submission while the first is queued was not refused:\n{again.stderr}")
        states = slurm.wait(ids, timeout=900)
        if len(states) < len(ids):
            fail(f"scontrol lists {len(states)} jobs and array tasks for {len(ids)} submitted: {states}")
        check_done(slurm, states, "study --slurm")
        for name in ("tables.md", "summary.json"):
            if open(W("study_local", name), "rb").read() != open(W("study_slurm", name), "rb").read():
                fail(f"study --slurm: {name} differs from the local study's")
        plan = json.load(open(W("study_slurm", "plan.json")))["jobs"]
        for job in plan:
            if not os.path.exists(W("study_slurm", job["dir"], "job.json")):
                fail(f"study --slurm: {job['label']} has no job.json")
        logs_dir = W("study_slurm", "slurm", "logs")
        ran = sum(open(os.path.join(logs_dir, f)).read().count(": 1 jobs run") for f in os.listdir(logs_dir))
        if ran != len(plan):
            fail(f"study --slurm: {ran} array tasks ran a job, the plan has {len(plan)}")
        print(f"ok: mjnav study --slurm: {len(plan)} jobs in {len(ids) - 1} array jobs and a report job "
              f"({time.time() - t0:.1f} s; locally {local_s:.1f} s); a second submission while queued is refused; "
              f"tables.md and summary.json equal the local study's byte for byte")
    print("ok: the cluster's daemons are stopped")


if __name__ == "__main__":
    main()
