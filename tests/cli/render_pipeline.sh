#!/usr/bin/env bash
# usage: render_pipeline.sh MJNAV WORKDIR SOURCE_DIR: render two generated kitchens, check
# --resume and --shard give the same bytes as one full run, export AVD and THOR-h5, import the
# AVD scan back, read every file with h5py and scipy, and check split/train input errors.
set -euo pipefail
mjnav="$1"; work="$2"; src="$3"
rm -rf "$work"; mkdir -p "$work"
"$mjnav" scenes generate --kind kitchen --out "$work/scenes" --count 2 --seed 3 --catalog primitives >/dev/null 2>&1
scenes=("$work/scenes/kitchen_0000" "$work/scenes/kitchen_0001")

"$mjnav" render "${scenes[@]}" --out "$work/full" --size 32 --jobs 2 >/dev/null 2>&1
# Interrupted: one scene missing, a staging file left behind; --resume finishes the same bytes.
"$mjnav" render "${scenes[@]}" --out "$work/part" --size 32 --jobs 1 >/dev/null 2>&1
rm "$work/part/kitchen_0001.h5"
touch "$work/part/kitchen_0001.h5.partial.tmp-99999"
out=$("$mjnav" render "${scenes[@]}" --out "$work/part" --size 32 --resume 2>&1)
diff -r "$work/full" "$work/part"
grep -q -- "--resume: 1 datasets were already complete and are kept as they are: kitchen_0000.h5" <<<"$out" \
  || { echo "render --resume did not say what it skipped: $out"; exit 1; }
grep -q "wrote 1 datasets into" <<<"$out" || { echo "render --resume miscounted: $out"; exit 1; }
# A render running beside a resumed one keeps its staging file (only dead runs' files go).
sleep 60 & other=$!
touch "$work/part/kitchen_0001.h5.partial.tmp-$other"
"$mjnav" render "${scenes[@]}" --out "$work/part" --size 32 --resume >/dev/null 2>&1
[ -f "$work/part/kitchen_0001.h5.partial.tmp-$other" ] || { echo "a live render's partial file was removed"; exit 1; }
kill "$other"; wait "$other" 2>/dev/null || true
rm "$work/part/kitchen_0001.h5.partial.tmp-$other"
# Two shards cover the set with the same bytes.
"$mjnav" render "${scenes[@]}" --out "$work/shards" --size 32 --shard 0/2 >/dev/null 2>&1
[ -f "$work/shards/kitchen_0000.h5" ] && [ ! -f "$work/shards/kitchen_0001.h5" ]
"$mjnav" render "${scenes[@]}" --out "$work/shards" --size 32 --shard 1/2 >/dev/null 2>&1
diff -r "$work/full" "$work/shards"
# Resuming with other settings is refused.
if "$mjnav" render "${scenes[@]}" --out "$work/full" --size 16 --resume >/dev/null 2>"$work/err"; then
  echo "resume with another --size should fail"; exit 1
fi
grep -q "exists with size 32" "$work/err"

"$mjnav" dataset info "$work/full/kitchen_0000.h5" | grep -q "kitchen_0000"
"$mjnav" dataset show "$work/full/kitchen_0000.h5" --state 1 --out "$work/sheet.png" >/dev/null
[ -s "$work/sheet.png" ]
"$mjnav" export "$work/full" --format avd --out "$work/avd" >/dev/null 2>&1
"$mjnav" export "$work/full" --format thor-h5 --out "$work/thor" >/dev/null 2>&1
# AVD's folders: Home_001_1, Home_002_1 in scene order; the import gives the scene back.
"$mjnav" scenes import-avd "$work/avd/Home_001_1" --out "$work/back" --size 32 >/dev/null 2>&1
"$mjnav" dataset info "$work/back/kitchen_0000.h5" | grep -q "kitchen_0000"
/usr/bin/python3 "$src/tests/cli/check_exports.py" "$work/full/kitchen_0000.h5" \
  "$work/avd/Home_001_1" "$work/thor/kitchen_0000.h5"
/usr/bin/python3 - "$work/full/kitchen_0000.h5" "$work/back/kitchen_0000.h5" <<'PY'
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r") for p in sys.argv[1:3])
for key in ("graph/next", "states/position", "states/heading", "states/node", "states/name", "nodes/position",
            "objects/id", "objects/category", "visibility/state", "visibility/object", "visibility/box",
            "visibility/fraction", "visibility/target_candidate"):
    assert np.array_equal(a[key][:], b[key][:]), key
for key in ("scene", "scene_hash", "views", "cell", "fov_deg", "source"):
    assert a.attrs[key] == b.attrs[key], key
print("ok: AVD round trip gives the dataset back (graph, poses, names, objects, boxes)")
PY
# A scene MuJoCo cannot compile, and an output folder that cannot be written.
cp -r "${scenes[0]}" "$work/broken"
echo '<mujoco><worldbody><geom type="nonsense"/></worldbody></mujoco>' > "$work/broken/scene.xml"
if "$mjnav" render "$work/broken" --out "$work/broken_out" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "broken/scene.xml: MuJoCo cannot compile it" "$work/err"
[ -z "$(ls -A "$work/broken_out")" ]
if "$mjnav" render "${scenes[0]}" --out "$src/CMakeLists.txt/x" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "cannot create directory" "$work/err"
# Splits and training inputs that do not fit the data.
"$mjnav" split make "$work/full" --train 1 --test 1 --targets-per-scene 3 --out "$work/split.json" >/dev/null
/usr/bin/python3 - "$work/split.json" "$work/split_other.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["train"] = ["elsewhere"]; s["scene_hash"]["elsewhere"] = "0"; s["targets"] = {"elsewhere": []}
json.dump(s, open(sys.argv[2], "w"))
PY
if "$mjnav" train --data "$work/full" --split "$work/split_other.json" --out "$work/run" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "split_other.json: scene 'elsewhere' is not in" "$work/err"
if "$mjnav" train --data "$work/full" --split "$work/split.json" --out "$work/run" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "images are 32x32, the model takes 64" "$work/err"
if "$mjnav" split make "$work/full" --train 2 --test 1 --out "$work/s3.json" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "2 scenes, but --train 2 and --test 1 ask for 3" "$work/err"
# Benchmark inputs: an agent spec that does not parse, a run without a checkpoint, a suite
# that cannot find its tasks (kitchens have no couch).
if "$mjnav" bench --data "$work/full" --split "$work/split.json" --agent walker --out "$work/b" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "\-\-agent walker: expected random, oracle, neonav:RUN_DIR" "$work/err"
if "$mjnav" bench --data "$work/full" --split "$work/split.json" --agent "neonav:$work/nowhere" --out "$work/b" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "nowhere: no checkpoint.pt" "$work/err"
if "$mjnav" bench --data "$work/full" --split "$work/split.json" --agent random --out "$work/b" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "category Couch: no target-view candidates in the 1 test scenes" "$work/err"
if "$mjnav" bench --data "$work/full" --split "$work/split_other.json" --agent random --out "$work/b" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "scene 'elsewhere' is not in" "$work/err"
# Tasks given back with --tasks: the same seed gives identical results; tasks for other data
# (another hash) and a target out of range are refused.
/usr/bin/python3 - "$work/split.json" "$work/full" "$work" <<'PY'
import json, sys, h5py
split, data, work = json.load(open(sys.argv[1])), sys.argv[2], sys.argv[3]
scene = split["test"][0]
f = h5py.File(f"{data}/{scene}.h5", "r")
n = f["states/position"].shape[0]
tasks = {"scene_hash": {scene: f.attrs["scene_hash"]},
         "tasks": [{"scene": scene, "group": "all", "start": s, "target": (s * 7 + 3) % n} for s in range(0, n, 5)]}
json.dump(tasks, open(f"{work}/tasks.json", "w"))
tasks["scene_hash"][scene] = "0123"
json.dump(tasks, open(f"{work}/tasks_other.json", "w"))
tasks["scene_hash"][scene] = f.attrs["scene_hash"]; tasks["tasks"][2]["target"] = n + 5
json.dump(tasks, open(f"{work}/tasks_range.json", "w"))
PY
for run in a b; do
  "$mjnav" bench --data "$work/full" --split "$work/split.json" --agent random --agent oracle \
    --tasks "$work/tasks.json" --seed 4 --out "$work/bench_$run" >/dev/null 2>&1
done
cmp "$work/bench_a/results.json" "$work/bench_b/results.json"
grep -q "| Oracle (fewest actions) | 100.0 / 100.0 |" "$work/bench_a/table.md"
if "$mjnav" bench --data "$work/full" --split "$work/split.json" --agent oracle --tasks "$work/tasks_other.json" --out "$work/b" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "tasks_other.json: scene_hash.kitchen_000[01]: is 0123" "$work/err"
if "$mjnav" bench --data "$work/full" --split "$work/split.json" --agent oracle --tasks "$work/tasks_range.json" --out "$work/b" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "tasks_range.json: tasks\[2\].target: .* is out of range" "$work/err"
/usr/bin/python3 -c "import json,sys; t=json.load(open(sys.argv[1])); t['suite']='sideways'; json.dump(t, open(sys.argv[2], 'w'))" \
  "$work/tasks.json" "$work/tasks_suite.json"
if "$mjnav" bench --data "$work/full" --split "$work/split.json" --agent oracle --tasks "$work/tasks_suite.json" --out "$work/b" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "tasks_suite.json: suite: 'sideways' is not a suite" "$work/err"
# --tasks runs its own suite: another --suite beside it is refused, naming both.
if "$mjnav" bench --data "$work/full" --split "$work/split.json" --agent oracle --tasks "$work/tasks.json" --suite semantic --out "$work/b" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q -- "--suite semantic: .*tasks.json holds cross-scene tasks" "$work/err"
/usr/bin/python3 -c "import json,sys; t=json.load(open(sys.argv[1])); t['tasks'][1]['goal']='Spaceship'; json.dump(t, open(sys.argv[2], 'w'))" \
  "$work/tasks.json" "$work/tasks_goal.json"
if "$mjnav" bench --data "$work/full" --split "$work/split.json" --agent oracle --tasks "$work/tasks_goal.json" --out "$work/b" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "tasks_goal.json: tasks\[1\].goal: 'Spaceship' is not a semantic goal label" "$work/err"
# The other suites where the kitchens cannot hold them: cross-target needs novel targets 14 to
# 16 actions from a trained one, semantic goals a couch (both run end to end in the demo and
# the unit tests).
if "$mjnav" bench --data "$work/full" --split "$work/split.json" --agent random --suite cross-target \
  --tasks-per-group 20 --novel-targets 5 --out "$work/b" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "cross-target: bin \[14,16\]: no novel target view lies 14 to 16 actions from a trained target (.* at 1 to" "$work/err"
if "$mjnav" bench --data "$work/full" --split "$work/split.json" --agent random --suite semantic --out "$work/b" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "semantic: category .*: no target-view candidates in the 1 test scenes" "$work/err"
# Tasks of the cross-target kind run on the split's training scenes.
/usr/bin/python3 - "$work/split.json" "$work/full" "$work/tasks_train.json" <<'PY'
import json, sys, h5py
split = json.load(open(sys.argv[1]))
scene = split["train"][0]
f = h5py.File(f"{sys.argv[2]}/{scene}.h5", "r")
n = f["states/position"].shape[0]
json.dump({"suite": "cross-target", "scene_hash": {scene: f.attrs["scene_hash"]},
           "tasks": [{"scene": scene, "group": "[2,3]", "start": s, "target": (s * 3 + 2) % n} for s in range(1, n, 9)]},
          open(sys.argv[3], "w"))
PY
"$mjnav" bench --data "$work/full" --split "$work/split.json" --agent oracle --tasks "$work/tasks_train.json" \
  --out "$work/bench_train" >/dev/null 2>&1
grep -q "Cross-target .*| Oracle (fewest actions) | 100.0 / 100.0 |" <(tr '\n' ' ' < "$work/bench_train/table.md")
# Imported AVD scans through bench: random and oracle need only their graphs and positions.
"$mjnav" scenes import-avd "$work/avd/Home_002_1" --out "$work/back" --size 32 >/dev/null 2>&1
/usr/bin/python3 - "$work/back" "$work" <<'PY'
import json, sys, h5py
back, work = sys.argv[1], sys.argv[2]
hashes = {k: h5py.File(f"{back}/{k}.h5", "r").attrs["scene_hash"] for k in ("kitchen_0000", "kitchen_0001")}
n = h5py.File(f"{back}/kitchen_0000.h5", "r")["states/position"].shape[0]
json.dump({"format": "mjnav-split", "seed": 0, "train": ["kitchen_0001"], "test": ["kitchen_0000"],
           "targets": {"kitchen_0001": []}, "scene_hash": hashes}, open(f"{work}/split_avd.json", "w"))
json.dump({"scene_hash": {"kitchen_0000": hashes["kitchen_0000"]},
           "tasks": [{"scene": "kitchen_0000", "group": "scan", "start": s, "target": (s * 5 + 1) % n}
                     for s in range(0, n, 7) if s != (s * 5 + 1) % n]}, open(f"{work}/tasks_avd.json", "w"))
PY
"$mjnav" bench --data "$work/back" --split "$work/split_avd.json" --agent random --agent oracle \
  --tasks "$work/tasks_avd.json" --out "$work/bench_avd" >/dev/null
grep -q "| Oracle (fewest actions) | 100.0 / 100.0 |" "$work/bench_avd/table.md"
# The report of two bench folders: every picture it links exists and is SVG; curves are monotone.
"$mjnav" report "$work/bench_a/" "$work/bench_avd" --out "$work/report/report.md" >/dev/null
if "$mjnav" report "$work/scenes" --out "$work/r.md" 2>"$work/err" >/dev/null; then exit 1; fi
grep -q "scenes: no table.md (not a folder written by mjnav bench)" "$work/err"
/usr/bin/python3 - "$work/report/report.md" "$work/bench_a" <<'PY'
import csv, os, re, sys, xml.etree.ElementTree as ET
page, bench = sys.argv[1], sys.argv[2]
text = open(page).read()
links = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
assert any(l.endswith("curve_steps.svg") for l in links) and any("maps/" in l for l in links), links
for l in links:
    ET.parse(os.path.join(os.path.dirname(page), l))  # every picture exists and is well-formed SVG
# Two bench folders (stop on), each with its SR / SPL table, its metric SPL table and its stop
# precision / recall table.
assert text.count("| Oracle (fewest actions) |") == 6 and "## bench_a\n" in text and "## bench_avd\n" in text
rows = list(csv.DictReader(open(f"{bench}/curve_threshold.csv")))
oracle = [float(r["sr_fraction_mean"]) for r in rows if r["agent"] == "Oracle (fewest actions)"]
assert oracle == sorted(oracle) and len(oracle) == 12, oracle  # success grows with the threshold
steps = [float(r["sr_fraction_mean"]) for r in csv.DictReader(open(f"{bench}/curve_steps.csv"))
         if r["agent"] == "Oracle (fewest actions)"]
assert steps == sorted(steps) and steps[-1] == 1.0
print("ok: report with %d pictures, curves monotone" % len(links))
PY
# The tasks as Habitat episodes: json.gz with its fields; a heading turns Habitat's -z forward
# onto our heading (ours (x, y, z) is Habitat's (x, z, -y)).
"$mjnav" export-tasks "$work/bench_a/tasks.json" --data "$work/full" --split "$work/split.json" \
  --format habitat --out "$work/test.json.gz" >/dev/null
/usr/bin/python3 - "$work/test.json.gz" "$work/full" "$work/bench_a/tasks.json" <<'PY'
import gzip, json, math, sys, h5py
episodes = json.load(gzip.open(sys.argv[1]))["episodes"]
tasks = json.load(open(sys.argv[3]))["tasks"]
assert len(episodes) == len(tasks) > 0
for e, t in zip(episodes, tasks):
    for key in ("episode_id", "scene_id", "start_position", "start_rotation", "goals", "info"):
        assert key in e, key
    assert "geodesic_distance" in e["info"] and e["goals"][0]["radius"] == 1.0
    # Habitat's SPL reads geodesic_distance as the navmesh geodesic: at least the straight line
    # in the plane, at most the lattice moves' length (kept as grid_geodesic_distance).
    line = math.hypot(e["goals"][0]["position"][0] - e["start_position"][0], e["goals"][0]["position"][2] - e["start_position"][2])
    assert line - 1e-6 <= e["info"]["geodesic_distance"] <= e["info"]["grid_geodesic_distance"] + 1e-6, (line, e["info"])
    f = h5py.File(f"{sys.argv[2]}/{t['scene']}.h5", "r")
    p = f["states/position"][t["start"]]
    assert abs(e["start_position"][0] - p[0]) < 1e-9 and abs(e["start_position"][2] + p[1]) < 1e-9
    x, y, z, w = e["start_rotation"]
    theta = 2 * math.atan2(y, w)  # turn about Habitat's y axis; -z goes to (-sin, -cos)
    h = math.radians(f["states/heading"][t["start"]])
    assert abs(-math.sin(theta) - math.cos(h)) < 1e-9 and abs(-math.cos(theta) + math.sin(h)) < 1e-9
print("ok: %d Habitat episodes, positions and headings in Habitat's frame" % len(episodes))
PY
echo "ok: render, resume, shards, info, show, export, import-avd, split, train, bench (four suites, AVD), report and export-tasks checks"
