#!/usr/bin/env python3
"""mjnav.Dataset and mjnav.Split (python/) against another reader of the same files: h5py for
the dataset (the native HDF5 layout, dataset/native_format.cpp) and json for split.json. A round
trip through our own reader would hide the same mistake on both sides.

Usage: test_dataset.py MJNAV_EXECUTABLE BUILD_PYTHON_DIR WORK_DIR"""
import gc
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

import houses

mjnav_exe, package_dir, work = sys.argv[1], sys.argv[2], sys.argv[3]
mjnav = houses.import_mjnav(package_dir)


def run(*args):
    return houses.run(mjnav_exe, *args)


houses.make_houses(mjnav_exe, work)
path = f"{work}/data/house_0000.h5"

# The dataset, field by field, against h5py.
d = mjnav.Dataset(path)
with h5py.File(path, "r") as f:
    s = f["states/position"].shape[0]
    assert d.num_states == s and s > 0, (d.num_states, s)
    assert np.array_equal(d.positions, f["states/position"][()])
    assert np.array_equal(d.headings, f["states/heading"][()])
    assert np.array_equal(d.nodes, f["states/node"][()])
    assert np.array_equal(d.next, f["graph/next"][()])
    assert np.array_equal(d.has_view, f["states/has_view"][()])
    assert np.array_equal(d.node_positions, f["nodes/position"][()])
    assert d.names == [n.decode() if isinstance(n, bytes) else n for n in f["states/name"][()]]
    assert d.num_nodes == f["nodes/position"].shape[0]
    assert d.views_per_node * d.num_nodes == d.num_states
    for name, ours in (("rgb", d.rgb), ("depth", d.depth), ("semantic", d.semantic)):
        theirs = f["views/" + name][()]
        assert ours.shape[0] == s and ours.shape[1] == ours.shape[2] == 16, (name, ours.shape)
        assert np.array_equal(ours, theirs.reshape(ours.shape)), name
    assert d.rgb.dtype == np.uint8 and d.depth.dtype == np.float32 and d.semantic.dtype == np.int32
    ids = f["objects/id"][()]
    assert [o["id"] for o in d.objects] == list(ids)
    assert [o["category"] for o in d.objects] == [c.decode() if isinstance(c, bytes) else c
                                                   for c in f["objects/category"][()]]
    v = d.visibility
    assert np.array_equal(v["state"], f["visibility/state"][()])
    assert np.array_equal(v["object"], f["visibility/object"][()])
    assert np.array_equal(v["box"], f["visibility/box"][()])
    assert np.array_equal(v["fraction"], f["visibility/fraction"][()])
    assert np.array_equal(v["target_candidate"], f["visibility/target_candidate"][()].astype(bool))
assert d.modalities == ["rgb", "depth", "semantic"]
assert d.scene == "house_0000" and d.source == "render" and len(d.scene_hash) > 0
assert d.width == d.height == 16

# The arrays are views of the C++ dataset: no copy, read-only, alive after the Dataset is gone.
depth = d.depth
assert not depth.flags.owndata and not depth.flags.writeable
try:
    depth[0, 0, 0] = 1.0
    raise AssertionError("a dataset's views must be read-only")
except ValueError:
    pass
expected = float(np.asarray(depth, dtype=np.float64).sum())
del d
gc.collect()
assert float(np.asarray(depth, dtype=np.float64).sum()) == expected

# Metadata only.
meta = mjnav.Dataset(path, views=False)
assert meta.rgb is None and meta.depth is None and meta.semantic is None
assert meta.num_states == s

# The split against json.
split = mjnav.Split(f"{work}/split.json")
raw = json.load(open(f"{work}/split.json"))
assert split.train == raw["train"] and split.test == raw["test"], (split.train, raw)
for scene, views in split.targets.items():
    assert [t.state for t in views] == [t["state"] for t in raw["targets"][scene]]
    assert [t.category for t in views] == [t["category"] for t in raw["targets"][scene]]
# A target view is a view of its object's category.
train = mjnav.Dataset(f"{work}/data/{split.train[0]}.h5", views=False)
for t in split.targets[split.train[0]]:
    assert t.state in train.category_views(t.category), (t.state, t.category)

# Errors: mjnav.Error with the message the CLI prints after "mjnav: error: ".
for bad in [f"{work}/missing.h5", f"{work}/split.json"]:
    try:
        mjnav.Dataset(bad)
        raise AssertionError("no error for " + bad)
    except mjnav.Error as e:
        message = str(e)
    cli = subprocess.run([mjnav_exe, "dataset", "info", bad], capture_output=True, text=True, timeout=60)
    assert cli.returncode == 1 and cli.stderr.strip() == "mjnav: error: " + message, (cli.stderr, message)
    assert bad in message, message
with open(f"{work}/bad_split.json", "w") as out:
    json.dump(dict(raw, train=[1]), out)  # a number where a scene name belongs
try:
    mjnav.Split(f"{work}/bad_split.json")
    raise AssertionError("no error for a bad split")
except mjnav.Error as e:
    assert "bad_split.json" in str(e) and "train" in str(e), str(e)
assert issubclass(mjnav.Error, RuntimeError)
assert mjnav.__version__

# Datasets opened and dropped many times do not leak: resident memory is flat over 1,000 cycles.
def resident_mb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6


for _ in range(50):  # the allocator's arenas settle first
    mjnav.Dataset(path).depth.sum()
before = resident_mb()
for k in range(1000):  # every fifth with its views (an array outliving its dataset), the rest metadata
    if k % 5 == 0:
        mjnav.Dataset(path).depth.sum()
    else:
        mjnav.Dataset(path, views=False).next.sum()
gc.collect()
grown = resident_mb() - before
assert grown < 8, f"resident memory grew {grown:.1f} MB over 1,000 datasets"

shutil.rmtree(work)
print(f"python dataset and split: ok (resident memory {grown:+.1f} MB over 1,000 open/drop cycles)")
