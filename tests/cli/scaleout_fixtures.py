"""Small inputs for the scale-out tests (bench_shards.py, slurm.py): four primitive houses, their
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


def last_error(stderr):
    lines = stderr.strip().splitlines()
    return lines[-1] if lines else ""


def check_refused(name, results, pattern, out=None):
    """Each of `results` ((exit code, stdout, stderr) of one process, or of each rank) exited 1
    with an 'mjnav: error:' last line, one of them saying `pattern`, and `out` was not written."""
    seen = False
    for r, (code, _, stderr) in enumerate(results):
        line = last_error(stderr)
        if code != 1 or not line.startswith("mjnav: error:"):
            fail(f"{name}: process {r}: expected exit 1 and an 'mjnav: error:' line, got {code}: {stderr[-1500:]}")
        seen = seen or pattern in line
    if not seen:
        fail(f"{name}: no error said {pattern!r}: {[last_error(e) for _, _, e in results]}")
    if out and os.path.exists(out):
        fail(f"{name}: {out} was written by a refused command")
    print(f"ok: {name}: {last_error(results[0][2])}")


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
        return ["scenes", "generate", "--out", out, "--count", "4", "--seed", "4", "--catalog", "primitives",
                "--rooms", "3:3"]

    def train_args(self, out, *extra):
        return ["train", "--data", self.data, "--split", self.split, "--preset", "cpu", "--epochs1", "1",
                "--epochs2", "2", "--optimizer", "adam", "--seed", "0", "--threads", "1", "--out", out] + list(extra)

    def stage2_args(self, out, *extra):
        """Stage 2 from the fixture's stage 1 (self.run), the encoder frozen: what N ranks train
        as one does up to float rounding (stage 1's batch norm sees each rank's rows only). SGD:
        Adam divides by the gradients' running magnitude, which turns the rounding of a
        near-zero gradient into a whole step of either sign."""
        return ["train", "--data", self.data, "--split", self.split, "--preset", "cpu", "--encoder", self.run,
                "--epochs2", "2", "--optimizer", "sgd", "--lr2", "0.01", "--seed", "0", "--threads", "1",
                "--out", out] + list(extra)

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
    mjnav_run(mjnav, ["split", "make", fx.data, "--train", "3", "--test", "1", "--targets-per-scene", "2",
                      "--seed", "0", "--out", fx.split])
    if train:
        mjnav_run(mjnav, fx.train_args(fx.run))
    return fx


def checkpoint_tensors(path):
    """Every parameter and buffer of a NeoNav checkpoint, read with PyTorch (python3-torch)."""
    import torch
    module = torch.jit.load(path)
    tensors = {}
    for part in ("encoder", "heads"):
        sub = getattr(module, part)
        for name, t in list(sub.named_parameters()) + list(sub.named_buffers()):
            tensors[part + "." + name] = t.detach().double()
    return tensors


def weights_close(a_path, b_path, rel=1e-4):
    """The largest difference of two checkpoints' tensors relative to the tensor's largest
    magnitude, and its tensor; fails above `rel`."""
    a, b = checkpoint_tensors(a_path), checkpoint_tensors(b_path)
    if a.keys() != b.keys():
        fail(f"{a_path} and {b_path} hold different tensors")
    worst, name = 0.0, ""
    for k in a:
        d = (a[k] - b[k]).abs().max().item() / max(a[k].abs().max().item(), 1e-12)
        if d > worst:
            worst, name = d, k
    if worst > rel:
        fail(f"{b_path} differs from {a_path} by {worst:.3g} (relative) in {name}, above {rel}")
    return worst, name
