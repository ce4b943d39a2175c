#!/usr/bin/python3
"""scenes import on real models nobody here wrote (Debian's assimp-testmodels).

usage: mesh_import.py MJNAV WORK_DIR

- The furnished IFC house AC14-FZK-Haus.ifc (two storeys, floor slabs with thickness, door
  leaves, terrain): both floors found (0.00 m and 2.70 m), its furniture as objects with
  categories, the doors named among what blocks floor; with the doors and the terrain dropped
  (--exclude) the ground floor's rooms are navigable, --storey 1 stands on the upper floor; the
  house renders, splits (target views of its furniture) and runs the cross-target suite.
- glTF is y up without --up; a model far too small for a room gets a --scale warning.
- split make on a scene without objects says so.
"""

import json
import os
import shutil
import subprocess
import sys

import h5py

mjnav, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
MODELS = "/usr/share/assimp/models"
FZK = MODELS + "/IFC/AC14-FZK-Haus.ifc"
W = lambda *p: os.path.join(work, *p)


def run(*args, ok=True):
    r = subprocess.run([mjnav] + [str(a) for a in args], capture_output=True, text=True)
    if ok and r.returncode != 0:
        sys.exit("mjnav %s failed:\n%s" % (" ".join(map(str, args)), r.stderr[-3000:]))
    return r


out = run("scenes", "import", FZK, "--out", W("fzk_all")).stdout
assert "floor levels found (up axis y): 0.00 m (" in out and ", 2.70 m (" in out, out
spec = json.load(open(W("fzk_all", "scene.json")))
categories = {o["category"] for o in spec["objects"]}
for c in ("Bed", "Toilet", "Bathtub", "Sink", "Cabinet", "Desk", "Chair"):
    assert c in categories, (c, categories)
n_objects = len(spec["objects"])
assert n_objects >= 15, n_objects
assert "floor points blocked most by:" in out
assert "hint: IFC door leaves (IfcDoor_*) close the rooms they stand in: --exclude IfcDoor opens them" in out, out
assert "hint: the site's terrain (IfcSite_*) is floor too" in out, out

ground = run("scenes", "import", FZK, "--exclude", "IfcDoor|IfcSite", "--out", W("fzk")).stdout
n_ground = int(ground.strip().split()[-5])
assert "--exclude dropped" in ground and n_ground >= 200 and "hint:" not in ground, ground
spec = json.load(open(W("fzk", "scene.json")))
assert spec["import"]["exclude"] == "IfcDoor|IfcSite" and spec["import"]["up"] == "y"
upper = run("scenes", "import", FZK, "--exclude", "IfcDoor|IfcSite", "--storey", "1", "--out", W("fzk_upper")).stdout
assert "floor used: 2.70 m (--storey)" in upper and int(upper.strip().split()[-5]) >= 100, upper
print("ok: the FZK house: floors at 0.00 and 2.70 m, %d objects (%s), %d ground-floor nodes without doors"
      % (n_objects, ", ".join(sorted(c for c in categories if c)), n_ground))

run("render", W("fzk"), "--out", W("data"), "--size", "32")
with h5py.File(W("data", "fzk.h5"), "r") as f:
    cats = {c.decode() for c in f["objects/category"][:]}
    assert "Bed" in cats and f["visibility/target_candidate"][:].sum() > 0
run("split", "make", W("data"), "--train", "1", "--test", "0", "--targets-per-scene", "5", "--out", W("split.json"))
targets = json.load(open(W("split.json")))["targets"]["fzk"]
assert len(targets) == 5, targets
run("bench", "--data", W("data"), "--split", W("split.json"), "--agent", "random", "--agent", "oracle",
    "--suite", "cross-target", "--tasks-per-group", "10", "--novel-targets", "10", "--out", W("bench"))
table = open(W("bench", "table.md")).read()
assert "| Oracle (fewest actions) | 100.0 / 100.0 | 100.0 / 100.0 | 100.0 / 100.0 | 100.0 / 100.0 | 100.0 / 100.0 |" in table, table
print("ok: the imported house renders, splits (target views of %s) and benchmarks (cross-target)"
      % ", ".join(sorted({t["category"] for t in targets})))

# glTF: y up by specification; a 1 m box is no room (a model far too large gets the
# centimetre and millimetre suggestions: unit-tested, as a 743 m engine takes minutes to grid).
r = run("scenes", "import", MODELS + "/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", "--out", W("box"))
assert "(up axis y)" in r.stdout, r.stdout
assert "spans 1.00 m after --scale 1: too small for a room; give --scale" in r.stderr, r.stderr

# A scene without objects cannot be split, and the error says why.
with open(W("room.obj"), "w") as f:
    f.write("o floor\nv 0 0 0\nv 4 0 0\nv 4 3 0\nv 0 3 0\nf 1 2 3\nf 1 3 4\n")
run("scenes", "import", W("room.obj"), "--out", W("room"))
run("render", W("room"), "--out", W("room_data"), "--size", "16")
r = run("split", "make", W("room_data"), "--train", "1", "--test", "0", "--out", W("s.json"), ok=False)
assert r.returncode == 1 and "the scene has no objects" in r.stderr, r.stderr
print("ok: glTF y up, a --scale warning for a 1 m box, split make names a scene without objects")
