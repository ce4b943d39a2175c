#!/usr/bin/env python3
"""usage: dataset_info.py MJNAV WORKDIR

`mjnav dataset info` on a rendered house, checked against the file read with h5py: its states,
images and the share of depth pixels with no return (what a house without ceilings shows)."""
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

mjnav, work = (os.path.abspath(a) for a in sys.argv[1:3])
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.chdir(work)


def run(*args):
    p = subprocess.run([mjnav, *args], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("mjnav %s failed:\n%s" % (" ".join(args), p.stderr))
    return p.stdout


run("scenes", "generate", "--out", "scenes", "--count", "1", "--seed", "2", "--catalog", "primitives", "--rooms", "3:3")
run("render", "scenes/house_0000", "--out", "data", "--size", "32")
info = json.loads(run("dataset", "info", "data/house_0000.h5", "--json"))
with h5py.File("data/house_0000.h5", "r") as f:
    depth = f["views/depth"][...]
    assert info["states"] == depth.shape[0] and info["width"] == depth.shape[2], (info["states"], depth.shape)
    expected = float(np.mean(depth == 0))
assert 0 < expected < 1, expected
assert abs(info["depth_no_return_fraction"] - expected) < 1e-9, (info["depth_no_return_fraction"], expected)
text = run("dataset", "info", "data/house_0000.h5")
assert "no return in %.1f%% of the pixels" % (100 * expected) in text, text
print("ok: %d states, %.1f%% of the depth pixels without a return" % (info["states"], 100 * expected))
