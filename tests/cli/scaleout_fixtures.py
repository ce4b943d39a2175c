"""Small inputs for the scale-out tests (bench_shards.py, slurm.py): three primitive houses, their
64-pixel datasets, a split and a one-epoch NeoNav; and byte-for-byte folder comparison."""
import filecmp
import os
import subprocess
import sys


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def mjnav_run(mjnav, args, env=None, cwd=None):
    p = subprocess.run([mjnav] + args, capture_output=True, text=True, env=env, cwd=cwd)
    if p.returncode != 0:
        fail(f"mjnav {' '.join(args)}: exit {p.returncode}\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p.stdout


def files_under(root):
    found = []
    for base, _, names in os.walk(root):
        for name in names:
            found.append(os.path.relpath(os.path.join(base, name), root))
    return sorted(found)


def compare_trees(expected, actual, ignore=()):
    """Every file of `expected` exists in `actual` with the same bytes, and nothing else does."""
    a = [f for f in files_under(expected) if os.path.basename(f) not in ignore]
    b = [f for f in files_under(actual) if os.path.basename(f) not in ignore]
    if a != b:
        fail(f"{actual} holds {sorted(set(b) - set(a))} more and {sorted(set(a) - set(b))} fewer files than {expected}")
    for f in a:
        if not filecmp.cmp(os.path.join(expected, f), os.path.join(actual, f), shallow=False):
            fail(f"{os.path.join(actual, f)} differs from {os.path.join(expected, f)}")


class Fixtures:
    def __init__(self, root):
        self.root = root
        self.scenes = os.path.join(root, "scenes")
        self.data = os.path.join(root, "data")
        self.split = os.path.join(root, "split.json")
        self.run = os.path.join(root, "neonav_run")
        self.scene_dirs = []

    def generate_args(self, out):
        return ["scenes", "generate", "--out", out, "--count", "3", "--seed", "4", "--catalog", "primitives",
                "--rooms", "3:3"]

    def train_args(self, out):
        return ["train", "--data", self.data, "--split", self.split, "--preset", "cpu", "--epochs1", "1",
                "--epochs2", "2", "--optimizer", "adam", "--seed", "0", "--out", out]

    def bench_args(self, agents=None):
        args = ["bench", "--data", self.data, "--split", self.split, "--tasks-per-group", "4", "--stop", "on",
                "--scene-dir", self.scenes]
        for a in agents or ["random", "oracle", "neonav:" + self.run]:
            args += ["--agent", a]
        return args


def make_fixtures(mjnav, out, train=True):
    fx = Fixtures(os.path.join(out, "fixtures"))
    os.makedirs(fx.root, exist_ok=True)
    mjnav_run(mjnav, fx.generate_args(fx.scenes))
    fx.scene_dirs = [os.path.join(fx.scenes, d) for d in sorted(os.listdir(fx.scenes))]
    mjnav_run(mjnav, ["render"] + fx.scene_dirs + ["--out", fx.data, "--size", "64", "--jobs", "1"])
    mjnav_run(mjnav, ["split", "make", fx.data, "--train", "2", "--test", "1", "--targets-per-scene", "2",
                      "--seed", "0", "--out", fx.split])
    if train:
        mjnav_run(mjnav, fx.train_args(fx.run))
    return fx
