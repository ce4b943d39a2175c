"""What the Python package's tests share: the package on sys.path, the CLI, and two small
generated houses rendered into datasets with a split (1 training, 1 test house, 3 targets)."""
import os
import shutil
import subprocess
import sys


def import_mjnav(package_dir):
    """The package built into BUILD/python, ahead of anything installed."""
    sys.path.insert(0, package_dir)
    import mjnav
    return mjnav


def run(mjnav_exe, *args):
    """The CLI with `args`; fails the test on a non-zero exit, with its stderr."""
    r = subprocess.run([mjnav_exe, *args], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, (args, r.stderr)
    return r


def make_houses(mjnav_exe, work):
    """A fresh `work` with scenes/, data/ (16 x 16 views) and split.json."""
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run(mjnav_exe, "scenes", "generate", "--out", f"{work}/scenes", "--count", "2", "--seed", "5", "--catalog",
        "primitives", "--style", "flat")
    run(mjnav_exe, "render", f"{work}/scenes", "--out", f"{work}/data", "--size", "16", "--jobs", "2")
    run(mjnav_exe, "split", "make", f"{work}/data", "--train", "1", "--test", "1", "--targets-per-scene", "3",
        "--seed", "0", "--out", f"{work}/split.json")
