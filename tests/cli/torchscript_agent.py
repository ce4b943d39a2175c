#!/usr/bin/env python3
"""usage: torchscript_agent.py MJNAV WORKDIR README

`mjnav bench --agent torchscript:MODEL.pt` on modules written here by PyTorch (Debian's
python3-torch, the same 1.13 as libtorch-dev): the inputs follow the documented contract (checked
by a module whose first action depends on the front and target views' depth, read here with h5py,
and whose later ones depend on the previous action), the README's example runs as printed, and
bad modules fail with one clear line, among them one that never returns and one that allocates
16 GiB (the agent runs in its own process, under --agent-timeout and --agent-memory-gb)."""
import hashlib
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np
import torch

mjnav, work, readme = (os.path.abspath(a) for a in sys.argv[1:4])
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.chdir(work)


def run(*args, ok=True):
    p = subprocess.run([mjnav, *args], capture_output=True, text=True)
    if ok and p.returncode != 0:
        sys.exit("mjnav %s failed:\n%s" % (" ".join(args), p.stderr))
    return p


run("scenes", "generate", "--out", "scenes", "--count", "2", "--seed", "1", "--catalog", "primitives", "--rooms", "3:3")
run("render", "scenes/house_0000", "scenes/house_0001", "--out", "data", "--size", "32")
run("split", "make", "data", "--train", "1", "--test", "1", "--targets-per-scene", "2", "--out", "split.json")


class Contract(torch.nn.Module):
    """First action: rotate_ccw (4) when the front view is deeper on average than the target,
    else rotate_cw (5); then the other rotation than the previous action."""

    def __init__(self):
        super().__init__()
        self.mjnav_modality = "depth"
        self.mjnav_views = 4
        self.mjnav_name = "Scripted contract"

    def forward(self, views, goal, prev_action):
        b = views.shape[0]
        assert views.dim() == 5 and views.shape[1] == 4 and views.shape[2] == 1
        front = views[:, 0].mean(dim=(1, 2, 3))
        target = goal.mean(dim=(1, 2, 3))
        first = torch.where(front > target, torch.full([b], 4), torch.full([b], 5))
        after = torch.where(prev_action == 4, torch.full([b], 5), torch.full([b], 4))
        action = torch.where(prev_action < 0, first, after)
        return torch.nn.functional.one_hot(action, 7).float() * 10.0


torch.jit.script(Contract()).save("contract.pt")
p = run("bench", "--data", "data", "--split", "split.json", "--agent", "torchscript:contract.pt", "--suite", "cross-scene",
        "--tasks-per-group", "4", "--max-steps", "6", "--stop", "on", "--out", "bench")
# The contract it ran under, defaults named as such, and the module's digest in run_info.json.
contract = [l for l in p.stdout.splitlines() if l.startswith("contract.pt: run as ")]
assert len(contract) == 1 and "mjnav_views 4," in contract[0] and "mjnav_goal 'view' (default" in contract[0] \
    and "mjnav_stochastic false (default" in contract[0], p.stdout
models = json.load(open("bench/run_info.json"))["models"]
assert models == [{"agent": "torchscript:contract.pt", "file": os.path.abspath("contract.pt"),
                   "sha256": hashlib.sha256(open("contract.pt", "rb").read()).hexdigest()}], models
results = json.load(open("bench/results.json"))
assert results["agents"][0]["agent"] == "Scripted contract", results["agents"][0]["agent"]
assert "Scripted contract" in open("bench/table.md").read()
tasks = json.load(open("bench/tasks.json"))
episodes = results["agents"][0]["episodes"]
assert len(episodes) >= 4, len(episodes)
checked = 0
for e in episodes:
    with h5py.File(os.path.join("data", e["scene"] + ".h5"), "r") as f:
        depth = f["views/depth"]
        front, goal = float(np.mean(depth[e["start"]])), float(np.mean(depth[e["target"]]))
    expected = [4 if front > goal else 5]
    while len(expected) < 6:
        expected.append(5 if expected[-1] == 4 else 4)
    if abs(front - goal) > 1e-3:  # a near tie may round either way in float32
        assert e["actions"] == expected, (e["actions"], expected)
        checked += 1
assert checked >= 3, checked

# The README's example, as printed there.
text = open(readme).read()
start = text.index("```python\n", text.index("## Bring your own agent")) + len("```python\n")
open("readme_example.py", "w").write(text[start:text.index("```", start)])
subprocess.run([sys.executable, "readme_example.py"], check=True)
run("bench", "--data", "data", "--split", "split.json", "--agent", "torchscript:my_agent.pt", "--suite", "cross-scene",
    "--tasks-per-group", "2", "--max-steps", "5", "--out", "bench_readme")
assert json.load(open("bench_readme/results.json"))["agents"][0]["agent"] == "MyAgent"


def refused(name, module_or_bytes, expect, *extra):
    path = name + ".pt"
    if isinstance(module_or_bytes, bytes):
        open(path, "wb").write(module_or_bytes)
    else:
        torch.jit.script(module_or_bytes).save(path)
    p = run("bench", "--data", "data", "--split", "split.json", "--agent", "torchscript:" + path, *extra,
            "--tasks-per-group", "2", "--max-steps", "3", "--out", "out_" + name, ok=False)
    line = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""
    assert p.returncode != 0 and expect in line and path in line, (name, p.returncode, p.stderr)
    assert not os.path.exists("out_" + name), name


class FiveViews(Contract):
    def __init__(self):
        super().__init__()
        self.mjnav_views = 5


class TextViews(Contract):
    def __init__(self):
        super().__init__()
        self.mjnav_views = "four"


class WrongShape(torch.nn.Module):
    def forward(self, views, goal, prev_action):
        return torch.zeros(views.shape[0], 6)


class Labels(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.mjnav_goal = "label"

    def forward(self, views, goal, prev_action):
        return torch.zeros(views.shape[0], 7)


class Forever(torch.nn.Module):
    def forward(self, views, goal, prev_action):
        x = torch.zeros(1)
        while bool(x[0] > -1.0):
            x = x + 1.0
        return torch.zeros(views.shape[0], 7)


class Greedy(torch.nn.Module):
    def forward(self, views, goal, prev_action):
        big = torch.ones(1 << 20, 1 << 12)  # 16 GiB
        return big[: views.shape[0], :7]


class Raises(torch.nn.Module):
    def forward(self, views, goal, prev_action):
        return torch.zeros(views.shape[0], 7)[torch.tensor([1 << 40])]  # an index out of range


# The module runs in its own process: a call that never returns, an allocation without bound and
# an error are each one line naming the module and the limit, and bench goes on no longer.
refused("forever", Forever(), "did not end within 3 s (--agent-timeout)", "--agent-timeout", "3")
refused("greedy", Greedy(), "GB the agent may take (--agent-memory-gb)", "--agent-memory-gb", "2")
refused("raises", Raises(), "forward failed on the documented inputs")
refused("not_torchscript", b"not a module", "not a TorchScript module")
refused("five_views", FiveViews(), "cannot feed a model of 5 views")
refused("text_views", TextViews(), "mjnav_views: not an integer")
refused("wrong_shape", WrongShape(), "expected [")
p = run("bench", "--data", "data", "--split", "split.json", "--agent", "torchscript:nonexistent.pt", "--out",
        "out_missing", ok=False)
assert p.returncode != 0 and "nonexistent.pt" in p.stderr, p.stderr
torch.jit.script(Labels()).save("labels.pt")
p = run("bench", "--data", "data", "--split", "split.json", "--agent", "torchscript:labels.pt", "--suite", "cross-scene",
        "--out", "out_labels", ok=False)
assert p.returncode != 0 and "takes category labels as goals" in p.stderr, p.stderr
print("ok: %d episodes followed the contract; bad modules refused with one line" % checked)
