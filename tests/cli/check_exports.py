#!/usr/bin/python3
"""Reads mjnav's files with the tools their users have (Debian's h5py and scipy).

usage: check_exports.py NATIVE.h5 AVD_SCAN_DIR THOR.h5
"""
import json
import os
import sys

import h5py
import numpy as np
import scipy.io

native_path, avd_dir, thor_path = sys.argv[1:4]

with h5py.File(native_path, "r") as f:
    s = f["states/position"].shape[0]
    k = int(f.attrs["views"])
    size = int(f.attrs["size"])
    assert f.attrs["format"] == "mjnav-dataset"
    for key in ("cell", "fov_deg", "camera_height", "scene_hash", "software_version", "licenses"):
        assert key in f.attrs, key
    assert f["views/rgb"].shape == (s, size, size, 3) and f["views/rgb"].dtype == np.uint8
    assert f["views/depth"].shape == (s, size, size) and f["views/depth"].dtype == np.float32
    assert f["views/semantic"].dtype == np.int32
    nxt = f["graph/next"][:]
    assert nxt.shape == (s, 6) and nxt.min() >= -1 and nxt.max() < s
    # rotate_ccw K times comes back to the same state
    t = np.arange(s)
    for _ in range(k):
        t = nxt[t, 4]
    assert (t == np.arange(s)).all()
    assert f["states/name"].shape == (s,)
    json.loads(f.attrs["licenses"])
    depth = f["views/depth"][:]
    assert depth.max() < 60 and depth.min() >= 0
    names = f["states/name"][:]
    heading = f["states/heading"][:]
    position = f["states/position"][:]

m = scipy.io.loadmat(os.path.join(avd_dir, "image_structs.mat"))
structs = m["image_structs"]
assert structs.shape == (1, s), structs.shape
# AVD's field order: its own scripts index the fields by position (camera[3] is world_pos).
fields = ("image_name", "t", "R", "world_pos", "direction", "quat", "scaled_world_pos", "image_id",
          "camera_id", "cluster_id")
assert structs.dtype.names[:len(fields)] == fields, structs.dtype.names
scale = float(m["scale"].ravel()[0])
first = structs[0, 0]
assert first["world_pos"].shape == (3, 1)
assert np.allclose(first["scaled_world_pos"].ravel(), first["world_pos"].ravel() * scale)
d = first["direction"].ravel()
assert abs(np.linalg.norm(d) - 1) < 1e-9
# AVD frame: ours (x, y, z) is (x, -z, y); heading from the direction vector.
assert abs(np.degrees(np.arctan2(d[2], d[0])) % 360 - heading[0]) < 1e-6
assert np.allclose(first["world_pos"].ravel(), [position[0, 0], -position[0, 2], position[0, 1]])
# COLMAP's convention: x_camera = R x_world + t, the camera looking along its +z.
R, t = first["R"], first["t"].ravel()
assert np.allclose(R @ first["world_pos"].ravel() + t, 0) and np.allclose(R[2], d)
with open(os.path.join(avd_dir, "annotations.json")) as a:
    ann = json.load(a)
assert len(ann) == s
name0 = str(first["image_name"][0])
assert name0.endswith(".jpg") and len(name0) == 19, name0
entry = ann[name0]
for link in ("forward", "backward", "left", "right", "rotate_ccw", "rotate_cw"):
    assert link in entry
    assert entry[link] == "" or entry[link] in ann
assert os.path.exists(os.path.join(avd_dir, "jpg_rgb", name0))
assert os.path.exists(os.path.join(avd_dir, "high_res_depth", name0[:-6] + "03.png"))

with h5py.File(thor_path, "r") as t:
    assert t["observation"].shape == (s, size, size, 3)
    assert t["location"].shape == (s, 2)
    assert t["rotation"].shape == (s,)
    assert t["graph"].shape == (s, 6)
    spd = t["shortest_path_distance"][:]
    assert spd.shape == (s, s) and (np.diag(spd) == 0).all()
    # one action apart wherever the graph has an edge
    g = t["graph"][:]
    rows, cols = np.nonzero(g >= 0)
    assert (spd[rows, g[rows, cols]] <= 1).all()

print("ok: h5py and scipy.io.loadmat read the native, AVD and THOR-h5 files (%d states)" % s)
