#!/usr/bin/env python3
"""usage: dataset_info.py MJNAV WORKDIR

`mjnav dataset info` on a rendered house, checked against the file read with h5py: its states,
images and the share of depth pixels with no return: a good share in a flat house (no ceilings),
next to none in a realistic one (ceilings, and backdrops behind the windows)."""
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


def no_return(style):
    run("scenes", "generate", "--out", style, "--count", "1", "--seed", "2", "--catalog", "primitives",
        "--rooms", "3:3", "--style", style)
    data = os.path.join(style, "data")
    run("render", os.path.join(style, "house_0000"), "--out", data, "--size", "32")
    file = os.path.join(data, "house_0000.h5")
    info = json.loads(run("dataset", "info", file, "--json"))
    with h5py.File(file, "r") as f:
        depth = f["views/depth"][...]
        assert info["states"] == depth.shape[0] and info["width"] == depth.shape[2], (info["states"], depth.shape)
        expected = float(np.mean(depth == 0))
    assert abs(info["depth_no_return_fraction"] - expected) < 1e-9, (info["depth_no_return_fraction"], expected)
    text = run("dataset", "info", file)
    assert "no return in %.1f%% of the pixels" % (100 * expected) in text, text
    print("ok: %s: %d states, %.2f%% of the depth pixels without a return" % (style, info["states"], 100 * expected))
    return expected


assert 0.05 < no_return("flat") < 1
assert no_return("realistic") < 0.001

# Contact sheets show a node's views in heading order whichever state is asked for.
sheets = []
for state in (0, 2, 3):
    run("dataset", "show", "realistic/data/house_0000.h5", "--state", str(state), "--out", "sheet_%d.png" % state)
    sheets.append(open("sheet_%d.png" % state, "rb").read())
assert sheets[0] == sheets[1] == sheets[2], "sheets of one node differ with the state asked for"
print("ok: the contact sheet of a node is the same for each of its states (headings in order)")

# catalog list: every column starts where its heading does.
lines = [l for l in run("catalog", "list", "--catalog", "primitives").splitlines() if l and not l.endswith(" models")]
header = lines[0]
starts = [header.index(h) for h in ("category", "name", "size", "triangles", "licence")]
for line in lines[1:]:
    for s in starts[:3]:
        assert line[s - 2:s] == "  " and line[s] != " ", (line, s)
    assert line[starts[4]:].strip() == "CC0", line
print("ok: catalog list aligns its %d rows under the headings" % (len(lines) - 1))
