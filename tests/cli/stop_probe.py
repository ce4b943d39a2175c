#!/usr/bin/python3
"""usage: stop_probe.py MJNAV WORKDIR

Agents that know they have arrived (docs/PROTOCOL.md, "Learning to stop"), on three generated
houses (two for training x 15 target views, one for testing), in a few minutes on 2 cores:

- the memorisation gate: NeoNav with the study's recipe, probed on every state of its own
  training targets, stops first in at least 70% of the in-region states with at least 70%
  precision (a model that cannot do this on its training data has a bug between labels and
  scores, or is under-trained);
- the new-target probe: the goal checker added to that run ranks in-region states of target
  views it was not trained on (novel views of the training houses, views of the test house)
  better than the training-free feature-distance rule on the same encoder, and stops with a
  precision far above the base rate;
- the flags' refusals.
"""
import json
import os
import shutil
import subprocess
import sys

MJNAV, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
# The study's NeoNav recipe (studies/paper-cpu.json) with 80 stage-2 epochs, what memorising the
# stop class takes on two houses (the study's 2 leave it never stopping), and the paper's
# unweighted cross-entropy: the study's stop weight 2 keeps the precision at the bar (80 epochs:
# 95.8% recall, 70.3% precision; 100: 89.3%, 68.6%), weight 1 clears it (90.3%, 89.1%); both
# measured on these houses (docs/PROTOCOL.md, "Learning to stop"). Then the study's goal-checker
# variant on top of it.
RECIPE = ["--schedule", "cpu", "--stage1-samples", "20000", "--epochs1", "1", "--epochs2", "80", "--stop-weight", "1"]
CHECKER = ["--goal-checker", "--act", "sample", "--checker-steps", "8000", "--checker-precision", "0.6"]


def run(*args, expect=0):
    p = subprocess.run([MJNAV, *args], cwd=WORK, capture_output=True, text=True)
    if p.returncode != expect:
        sys.exit(f"mjnav {' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p


def probe(run_dir, targets, name):
    out = f"probe_{name}.json"
    run("probe-stop", "--data", "data", "--split", "split.json", "--agent", f"neonav:{run_dir}",
        "--targets", targets, "--per-scene", "30", "--out", out)
    with open(os.path.join(WORK, out)) as f:
        return json.load(f)


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
run("scenes", "generate", "--out", "scenes", "--count", "3", "--seed", "1", "--rooms", "3:4")
run("render", "scenes", "--out", "data", "--size", "64")
run("split", "make", "data", "--train", "2", "--test", "1", "--targets-per-scene", "15", "--out", "split.json")
data = ["--data", "data", "--split", "split.json", "--seed", "0"]

run("train", "--agent", "neonav", *data, "--out", "neonav", *RECIPE)
mem = probe("neonav", "trained", "trained")["probe"]
print(f"memorisation: recall {mem['recall']:.3f}, precision {mem['precision']:.3f}, AUC {mem['auc']:.3f} "
      f"on {mem['pairs']} pairs ({mem['in_region']} in the region)")
assert mem["recall"] >= 0.7 and mem["precision"] >= 0.7, mem

run("train", "--agent", "neonav", *data, "--out", "checker", "--start-from", "neonav", *RECIPE, *CHECKER)
with open(os.path.join(WORK, "checker", "run.json")) as f:
    meta = json.load(f)
assert meta["stage"] == 3 and meta["model"]["goal_checker"] == 128 and meta["model"]["act"] == "sample", meta
assert 0 < meta["goal_checker"]["threshold"] < 1, meta["goal_checker"]
for targets in ("novel", "test"):
    result = probe("checker", targets, targets)
    gc, rule = result["probe"], result["feature_distance"]
    print(f"{targets} targets: goal checker AUC {gc['auc']:.3f} (recall {gc['recall']:.3f}, precision "
          f"{gc['precision']:.3f}, base rate {gc['base_rate']:.3f}); feature distance AUC {rule['auc']:.3f}")
    assert result["name"] == "NeoNav+GC (sampled, cpu)", result["name"]
    assert gc["auc"] > rule["auc"], (gc, rule)
    assert gc["precision"] >= 5 * gc["base_rate"], gc

# Refusals: one line naming the flag, nothing written.
p = run("train", "--agent", "neonav", *data, "--out", "x1", "--checker-steps", "10", expect=1)
assert "--checker-steps: give --goal-checker too" in p.stderr, p.stderr
p = run("train", "--agent", "td-a3c", *data, "--out", "x2", "--goal-checker", expect=1)
assert "--goal-checker: a flag of --agent neonav" in p.stderr, p.stderr
p = run("train", "--agent", "neonav", *data, "--out", "x3", "--start-from", "neonav", "--views", "1", *RECIPE, expect=1)
assert "--start-from neonav: model config field views" in p.stderr, p.stderr
p = run("train", "--agent", "neonav", *data, "--out", "x4", "--start-from", "nothing", *RECIPE, expect=1)
assert "--start-from nothing: no checkpoint.pt" in p.stderr, p.stderr
for d in ("x1", "x2", "x3", "x4"):
    assert not os.path.exists(os.path.join(WORK, d, "checkpoint.pt")), d
print("ok: the memorisation gate, the new-target probe and the refusals")
