#!/usr/bin/env python3
"""mjnav.bench (python/bench_binding.cpp) against `mjnav bench`: a Python policy that replays
the CLI oracle's actions, and a Python uniform random walk under the same seed, give results.json
and table.md byte-identical to the CLI's; a policy's bad answer, its own exception and an
out-of-range setting raise, and leave no results behind.

Usage: test_bench.py MJNAV_EXECUTABLE BUILD_PYTHON_DIR WORK_DIR"""
import json
import os
import shutil
import sys

import numpy as np

import houses

mjnav_exe, package_dir, work = sys.argv[1], sys.argv[2], sys.argv[3]
mjnav = houses.import_mjnav(package_dir)


def run(*args):
    return houses.run(mjnav_exe, *args)


def read(path):
    with open(path, "rb") as f:
        return f.read()


houses.make_houses(mjnav_exe, work)
common = dict(data=f"{work}/data", split=f"{work}/split.json", suite="cross-scene", tasks_per_group=15, seed=3,
              maps=1)
cli_flags = ["--data", common["data"], "--split", common["split"], "--suite", "cross-scene", "--tasks-per-group", "15",
             "--seed", "3", "--maps", "1"]

for agent in ("oracle", "random"):
    run("bench", *cli_flags, "--agent", agent, "--out", f"{work}/cli_{agent}")
cli = {a: json.load(open(f"{work}/cli_{a}/results.json")) for a in ("oracle", "random")}


class Replay:
    """The CLI oracle's actions, episode by episode (the bench numbers its episodes by task). The
    bench also runs every task for the distance-threshold curve (stop off, 40 steps, episodes
    numbered from 0 again; not in results.json): past the recorded actions it turns in place."""

    def __init__(self, results):
        entry = results["agents"][0]
        self.name = entry["agent"]
        self.actions = [e["actions"] for e in entry["episodes"]]
        self.calls = 0

    def __call__(self, batch):
        self.calls += 1
        assert set(batch) == {"scene", "state", "target", "prev_action", "goal_label", "episode", "step"}, batch.keys()
        assert all(v.dtype == np.int32 and v.shape == batch["state"].shape for v in batch.values())
        return np.array([self.actions[e][s] if s < len(self.actions[e]) else 4
                         for e, s in zip(batch["episode"], batch["step"])], dtype=np.int64)


replay = Replay(cli["oracle"])
mjnav.bench({"oracle": replay}, out=f"{work}/py_oracle", **common)
assert replay.calls > 0
for name in ("results.json", "table.md", "scores.json"):
    assert read(f"{work}/py_oracle/{name}") == read(f"{work}/cli_oracle/{name}"), name


class Seeing(Replay):
    """The replay again, asking for the views: every query's K depth views from its heading and its
    target view, as the dataset holds them (rotate_ccw steps: the next state's action 4)."""
    observations = "depth"

    def __init__(self, results, data):
        super().__init__(results)
        self.data = data

    def __call__(self, batch):
        d = self.data
        assert set(batch) >= {"depth", "target_depth"} and batch["depth"].shape[1:] == (4, d.height, d.width)
        for i, (state, target) in enumerate(zip(batch["state"], batch["target"])):
            views = [int(state)]
            for _ in range(3):
                views.append(int(d.next[views[-1]][4]))
            assert np.array_equal(batch["depth"][i], d.depth[views]), i
            assert np.array_equal(batch["target_depth"][i], d.depth[int(target)]), i
        rest = {k: v for k, v in batch.items() if k not in ("depth", "target_depth")}
        return super().__call__(rest)


split = mjnav.Split(common["split"])
seeing = Seeing(cli["oracle"], mjnav.Dataset(f"{common['data']}/{split.test[0]}.h5"))
mjnav.bench({"oracle": seeing}, out=f"{work}/py_seeing", **common)
assert read(f"{work}/py_seeing/results.json") == read(f"{work}/cli_oracle/results.json")


class Uniform:
    name = cli["random"]["agents"][0]["agent"]
    stochastic = True
    semantic_goals = True

    def __call__(self, batch):
        return np.full((len(batch["state"]), 7), 1.0 / 7, dtype=np.float32)


mjnav.bench({"random": Uniform()}, out=f"{work}/py_random", **common)
for name in ("results.json", "table.md", "scores.json"):
    assert read(f"{work}/py_random/{name}") == read(f"{work}/cli_random/{name}"), name
# A policy's name and label reach the tables through their sinks' escaping, as `--agent` text does.
hostile = Uniform()
hostile.name = 'evil\nname | <b>"x"</b>'
mjnav.bench({"lab\nel": hostile}, out=f"{work}/py_hostile", **common)
table = open(f"{work}/py_hostile/table.md").read()
html = open(f"{work}/py_hostile/table.html").read()
assert "evil\nname" not in table and "<b>" not in html, table
assert json.load(open(f"{work}/py_hostile/results.json"))["agents"][0]["agent"] == hostile.name
assert json.load(open(f"{work}/py_hostile/results.json"))["agents"][0]["spec"] == "lab\nel"
successes = sum(e["success"] for e in cli["oracle"]["agents"][0]["episodes"])
assert successes == len(cli["oracle"]["agents"][0]["episodes"]) > 0, successes  # the oracle always arrives


def refused(policy, expected, error=mjnav.Error, **settings):
    out = f"{work}/refused"
    shutil.rmtree(out, ignore_errors=True)
    try:
        mjnav.bench({"bad": policy}, out=out, **dict(common, **settings))
        raise AssertionError("no error: " + expected)
    except error as e:
        assert expected in str(e), (expected, str(e))
    assert not os.path.exists(f"{out}/results.json"), "a refused bench left results.json"


refused(lambda b: np.zeros((len(b["state"]), 3), np.float32), "returned an array of shape")
refused(lambda b: np.full(len(b["state"]), 9, np.int64), "action 9 for query 0 is not in 0..6")
refused(lambda b: np.full((len(b["state"]), 7), np.nan, np.float32), "is not a finite non-negative number")
refused(lambda b: np.zeros((len(b["state"]), 7), np.float32), "are all 0")
refused(lambda b: "north", "returned an array of shape () for")


def raises(batch):
    raise ValueError("the policy's own error")


refused(raises, "the policy's own error", error=ValueError)
refused(Uniform(), "mjnav.bench: tasks_per_group: must be an integer in [1, 1000000], got 0", tasks_per_group=0)
refused(Uniform(), "mjnav.bench: stop: expected on or off, got maybe", stop="maybe")
refused(Uniform(), "mjnav.bench: success_angle_deg: must be in [0, 180], got 200.0", success_angle_deg=200.0)
refused(42, "policy 'bad': is not callable")
deaf = Uniform()
deaf.observations = "sound"
refused(deaf, "policy 'bad': observations: unknown modality 'sound'")
refused(Uniform(), "missing", split=f"{work}/missing.json")

shutil.rmtree(work)
print("python bench: ok")
