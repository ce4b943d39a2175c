#!/usr/bin/env python3
"""mjnav study end to end on studies/tiny.json: bad study files are refused naming the field;
the study runs to its tables; killed with SIGKILL during a training job and resumed, it gives
the same tables.md and summary.json byte for byte (two jobs at a time, --jobs 2) and redoes
nothing that had finished. Split in two shards that run at once (--shard 0/2, and 1/2 taken
from Slurm's array variables) it gives the same bytes too; a job failing in one shard stops the
other, which names it; --only-job runs one job.

usage: study.py MJNAV OUT_DIR TINY_JSON"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def refused(mjnav, out, name, study, pattern):
    path = os.path.join(out, name + ".json")
    with open(path, "w") as f:
        json.dump(study, f)
    dest = os.path.join(out, name + "_out")
    p = subprocess.run([mjnav, "study", path, "--out", dest], capture_output=True, text=True)
    if p.returncode == 0:
        fail(f"{name}: exit 0 for a bad study file")
    if pattern not in p.stderr:
        fail(f"{name}: stderr lacks {pattern!r}: {p.stderr}")
    if os.path.exists(dest):
        fail(f"{name}: {dest} was created for a refused study")
    print(f"ok: {name}: {p.stderr.strip().splitlines()[-1]}")


def run(mjnav, study, dest, *extra):
    p = subprocess.run([mjnav, "study", study, "--out", dest, *extra], capture_output=True, text=True)
    if p.returncode != 0:
        fail(f"study {dest} exit {p.returncode}:\n{p.stdout}\n{p.stderr}")
    return p.stdout


def main():
    mjnav, out, tiny = sys.argv[1:4]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    with open(tiny) as f:
        base = json.load(f)
    # One copy beside the others so the relative paths resolve the same way.
    study = os.path.join(out, "tiny.json")
    shutil.copy(tiny, study)

    bad = json.loads(json.dumps(base))
    bad["agents"][0]["learning_rate"] = 1
    refused(mjnav, out, "unknown_field", bad, "agents[0].learning_rate: unknown field")
    bad = json.loads(json.dumps(base))
    bad["agents"][1]["agent"] = "dqn"
    refused(mjnav, out, "unknown_agent", bad, "agents[1].agent: unknown agent 'dqn'")
    bad = json.loads(json.dumps(base))
    bad["splits"][0]["train"] = 5
    refused(mjnav, out, "split_too_large", bad, "splits[0]: 5 training + 1 test scenes, but the study has 3 scenes")
    bad = json.loads(json.dumps(base))
    bad["suites"][0]["agents"].append("i2a")
    refused(mjnav, out, "suite_unknown_agent", bad, "suites[0].agents[4]: 'i2a' is not an agent of the study")

    # The whole study, uninterrupted.
    t0 = time.time()
    full = os.path.join(out, "full")
    log = run(mjnav, study, full)
    print(f"ok: the tiny study ran in {time.time() - t0:.0f} s")
    for name in ("tables.md", "summary.json", "study.md", "plan.json"):
        if not os.path.exists(os.path.join(full, name)):
            fail(f"no {name} in {full}")
    summary = json.load(open(os.path.join(full, "summary.json")))
    records = {(r["suite"], r["stop"], r["split"], r["agent"]): r for r in summary["records"]}
    oracle = records.get(("cross-scene", "on", "main", "Oracle (fewest actions)"))
    if not oracle or oracle["sr_mean"] != 1.0 or oracle["spl_actions_mean"] != 1.0 or oracle["stop_precision"] != 1.0:
        fail(f"the oracle's record is not SR 1 and SPL in actions 1 with stop precision 1: {oracle}")
    for key in ("sr_mean", "sr_std", "spl_actions_mean", "spl_actions_std", "stop_precision", "stop_recall", "seeds"):
        if key not in oracle:
            fail(f"summary record lacks {key}")
    if ("cross-scene", "off", "main-1", "NeoNav (cpu)") not in records:
        fail("no data-efficiency record (NeoNav on split main-1)")
    tables = open(os.path.join(full, "tables.md")).read()
    for text in ("↳ paper: Ours", "Data efficiency", "stop precision", "The paper's claims"):
        if text not in tables:
            fail(f"tables.md lacks {text!r}")

    # Again into the same folder: every job is reused, nothing runs.
    log = run(mjnav, study, full)
    if "0 jobs run" not in log:
        fail(f"a second run redid jobs:\n{log}")
    print("ok: a second run reuses every job")

    # Two jobs at a time, killed (SIGKILL) while a training job has written a checkpoint, then
    # resumed: the same bytes as one job at a time straight through.
    part = os.path.join(out, "killed")
    p = subprocess.Popen([mjnav, "study", study, "--out", part, "--jobs", "2"], stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    deadline = time.time() + 600
    killed_in = None
    while time.time() < deadline and p.poll() is None:
        jobs = os.path.join(part, "jobs")
        if os.path.isdir(jobs):
            for d in sorted(os.listdir(jobs)):
                run_dir = os.path.join(jobs, d, "run")
                if d.startswith("train-") and os.path.exists(os.path.join(run_dir, "checkpoint.pt")) \
                        and not os.path.exists(os.path.join(jobs, d, "job.json")):
                    killed_in = d
                    break
        if killed_in:
            p.send_signal(signal.SIGKILL)
            p.wait()
            break
        time.sleep(0.05)
    if not killed_in:
        fail("never saw a training job with a checkpoint and not done, to kill the study in")
    time.sleep(0.5)
    done_before = {d: os.path.getmtime(os.path.join(part, "jobs", d, "job.json"))
                   for d in os.listdir(os.path.join(part, "jobs"))
                   if os.path.exists(os.path.join(part, "jobs", d, "job.json"))}
    alive = []  # the study's jobs run in its folder: none may outlive it
    for pid in os.listdir("/proc"):
        try:
            if pid.isdigit() and os.readlink(f"/proc/{pid}/cwd") == os.path.realpath(part):
                alive.append(pid)
        except OSError:
            pass
    if alive:
        fail(f"jobs outlived the killed study: pids {alive}")
    log = run(mjnav, study, part, "--resume", "--jobs", "2")
    if "(resuming)" not in log:
        fail(f"the interrupted training job {killed_in} was not resumed:\n{log}")
    for d, mtime in done_before.items():
        if os.path.getmtime(os.path.join(part, "jobs", d, "job.json")) != mtime:
            fail(f"{d} had finished before the kill and was run again")
    for name in ("tables.md", "summary.json"):
        a = open(os.path.join(full, name), "rb").read()
        b = open(os.path.join(part, name), "rb").read()
        if a != b:
            fail(f"{name} after kill -9 in {killed_in} and --resume differs from the uninterrupted study")
    print(f"ok: killed in {killed_in}, resumed: tables.md and summary.json equal byte for byte; "
          f"{len(done_before)} finished jobs kept")

    # Two shards at once in one folder: shard 1 from Slurm's array variables, shard 0 from the
    # flag; shard 0 waits for shard 1 and writes the report.
    sharded = os.path.join(out, "sharded")
    array = dict(os.environ, SLURM_ARRAY_TASK_ID="1", SLURM_ARRAY_TASK_MIN="0", SLURM_ARRAY_TASK_MAX="1",
                 SLURM_ARRAY_TASK_COUNT="2")
    other = subprocess.Popen([mjnav, "study", study, "--out", sharded], env=array, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    log = run(mjnav, study, sharded, "--shard", "0/2")
    other_out, other_err = other.communicate()
    if other.returncode != 0:
        fail(f"shard 1/2 exit {other.returncode}:\n{other_out}\n{other_err}")
    if "shard 1/2 (from SLURM_ARRAY_TASK_ID): 5 of 10 jobs" not in other_out:
        fail(f"the second shard did not take 1/2 from the array variables:\n{other_out}")
    if "5 jobs run" not in log or "5 jobs run" not in other_out:
        fail(f"the shards did not split the 10 jobs 5 and 5:\n{log}\n{other_out}")
    for name in ("tables.md", "summary.json"):
        if open(os.path.join(full, name), "rb").read() != open(os.path.join(sharded, name), "rb").read():
            fail(f"{name} of the study in two shards differs from the study in one process")
    print("ok: --shard 0/2 and 1/2 (from SLURM_ARRAY_TASK_ID) at once: 5 jobs each, shard 0 wrote the "
          "report; tables.md and summary.json equal byte for byte")

    # A job that fails in shard 0 (TD-A3C's training, an invalid flag) stops shard 1, which waits
    # for it (its bench reads it), with a line naming the job and the shard.
    bad = json.loads(json.dumps(base))
    bad["agents"][1]["flags"]["--updates"] = -1
    bad_file = os.path.join(out, "failing.json")
    with open(bad_file, "w") as f:
        json.dump(bad, f)
    failing = os.path.join(out, "failing")
    shards = [subprocess.Popen([mjnav, "study", bad_file, "--out", failing, "--shard", f"{i}/2"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True) for i in (0, 1)]
    errs = [p.communicate(timeout=600)[1] for p in shards]
    if any(p.returncode == 0 for p in shards):
        fail(f"a shard exited 0 although a job failed: {[p.returncode for p in shards]}")
    if "study: train td-a3c seed 0 on main failed (exit status" not in errs[0]:
        fail(f"shard 0 does not name its failed job:\n{errs[0]}")
    if "study: train td-a3c seed 0 on main failed in shard 0/2 (exit status" not in errs[1]:
        fail(f"shard 1 does not name the job that failed in shard 0:\n{errs[1]}")
    print("ok: a job failing in shard 0 stops shard 1: " + errs[1].strip().splitlines()[-1])

    # One job at a time, as --slurm's array tasks run them: by number, then by key (reused).
    one = os.path.join(out, "one_job")
    log = run(mjnav, study, one, "--only-job", "1")
    key = json.load(open(os.path.join(one, "plan.json")))["jobs"][0]["key"]
    again = run(mjnav, study, one, "--only-job", key)
    if "1 jobs run" not in log or "0 jobs run, 1 reused" not in again:
        fail(f"--only-job 1, then --only-job {key}:\n{log}\n{again}")
    if os.path.exists(os.path.join(one, "tables.md")):
        fail("--only-job wrote the study's report")
    print("ok: --only-job runs one job (by number, then reused by key) and writes no report")


if __name__ == "__main__":
    main()
