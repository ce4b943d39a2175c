#!/usr/bin/python3
"""AVD scans in and out, checked the way AVD's own tools read them.

usage: avd_formats.py MJNAV WORK_DIR

1. Writes a scan as the Active Vision Dataset ships it (independently of mjnav: scipy.io.savemat,
   PIL): Home_011_1 with 12 views per location 30 degrees apart, images of one location up to
   12 cm apart, ".jpg" keys and links, world_pos in reconstruction units with a scale, cluster
   ids, a COLMAP cameras.txt, present_instance_names.txt and the root's instance_id_map.txt.
2. Imports it: every image found, names without ".jpg", 12 views per location, exact poses,
   instances named; a missing image fails naming it.
3. A test-only split of the scan (no training scene), the target images of the five cross-scene
   categories given per image: random and oracle run, the oracle scores metric SPL 1 (also on
   rotation-only tasks, L = 0).
4. NeoNav with 6 views on the 12-view scan (every second view), benchmarked on the test-only
   split; 5 views are refused.
5. Exports the imported dataset and reads the export with a faithful copy of the reading logic
   of AVD's own code (active_vision_dataset_processing: data_loading, visualizations, the gym
   environment), of the cognitive_planning and NeoNav environments, and of COLMAP's camera list;
   compares what they read with the dataset (h5py).
"""

import json
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np
import scipy.io
from PIL import Image

mjnav, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)

W, H = 96, 54                 # image size (AVD's are 1920 x 1080)
SCALE = 412.5                 # mm per reconstruction unit
FOVY = 60.0
COLS, ROWS, PITCH = 5, 4, 0.5  # locations, m
VIEWS = 12
HOME = "Home_011_1"


def run(*args, ok=True):
    r = subprocess.run([mjnav] + [str(a) for a in args], capture_output=True, text=True)
    if ok and r.returncode != 0:
        sys.exit("mjnav %s failed:\n%s" % (" ".join(map(str, args)), r.stderr[-3000:]))
    return r


def image_name(index):
    return "0011%d%06d0101" % (1, index)  # home 011, scan 1, camera 01, RGB


# ------------------------------------------------------------------ 1. a scan as AVD ships it
def write_shipped_scan(root):
    rng = np.random.default_rng(7)
    scan = os.path.join(root, HOME)
    os.makedirs(os.path.join(scan, "jpg_rgb"))
    os.makedirs(os.path.join(scan, "high_res_depth"))
    locations = [(c, r) for r in range(ROWS) for c in range(COLS)]
    loc_index = {cr: i for i, cr in enumerate(locations)}
    names, poses, structs, ann = [], {}, [], {}
    for li, (c, r) in enumerate(locations):
        for j in range(VIEWS):
            names.append(image_name(li * VIEWS + j + 1))
    for li, (c, r) in enumerate(locations):
        for j in range(VIEWS):
            i = li * VIEWS + j
            name = names[i]
            x = c * PITCH + rng.uniform(-0.05, 0.05)
            y = r * PITCH + rng.uniform(-0.05, 0.05)
            z = 1.1
            h = math.radians(30 * j)
            poses[name] = (x, y, z, 30.0 * j, li)
            world = np.array([x, -z, y]) * 1000 / SCALE        # AVD's frame, reconstruction units
            forward = np.array([math.cos(h), 0.0, math.sin(h)])
            down = np.array([0.0, 1.0, 0.0])
            R = np.stack([np.cross(down, forward), down, forward])
            t = -R @ world
            links = {"rotate_ccw": names[li * VIEWS + (j + 1) % VIEWS] + ".jpg",
                     "rotate_cw": names[li * VIEWS + (j - 1) % VIEWS] + ".jpg"}
            for key, turn in (("forward", 0), ("left", 3), ("backward", 6), ("right", 9)):
                links[key] = ""
                if j % 3 == 0:
                    q = (j + turn) % VIEWS
                    step = {0: (1, 0), 3: (0, 1), 6: (-1, 0), 9: (0, -1)}[q]
                    other = loc_index.get((c + step[0], r + step[1]))
                    if other is not None:
                        links[key] = names[other * VIEWS + j] + ".jpg"
            boxes = []
            if li == 7 and j in (0, 1):
                boxes.append([10, 5, 60, 40, 5, 1])      # coca_cola_glass_bottle
            if li == 12 and j == 6:
                boxes.append([40, 20, 50, 30, 10, 3])    # honey_bunches_of_oats_honey_roasted
            ann[name + ".jpg"] = dict(bounding_boxes=boxes, **links)
            structs.append({
                "image_name": name + ".jpg", "t": t.reshape(3, 1), "R": R,
                "world_pos": world.reshape(3, 1), "direction": forward.reshape(3, 1),
                "quat": np.array([[1.0], [0.0], [0.0], [0.0]]),
                "scaled_world_pos": (world * SCALE).reshape(3, 1), "image_id": float(i + 1),
                "camera_id": 1.0, "cluster_id": float(li + 1)})
            rgb = np.zeros((H, W, 3), np.uint8)
            rgb[:, :, 0] = (i * 37) % 256
            rgb[:, :, 1] = np.arange(W)[None, :] * 2
            rgb[:, :, 2] = np.arange(H)[:, None] * 4
            Image.fromarray(rgb).save(os.path.join(scan, "jpg_rgb", name + ".jpg"), quality=95)
            depth = np.full((H, W), 1000 + 5 * i, np.uint16)
            depth[0, 0] = 0  # no return
            Image.fromarray(depth).save(os.path.join(scan, "high_res_depth", name[:-2] + "03.png"))
    with open(os.path.join(scan, "annotations.json"), "w") as f:
        json.dump(ann, f)
    fields = ["image_name", "t", "R", "world_pos", "direction", "quat", "scaled_world_pos", "image_id",
              "camera_id", "cluster_id"]
    array = np.zeros((1, len(structs)), dtype=[(k, object) for k in fields])
    for i, e in enumerate(structs):
        for k in fields:
            array[0, i][k] = e[k]
    scipy.io.savemat(os.path.join(scan, "image_structs.mat"), {"image_structs": array, "scale": SCALE})
    fy = 0.5 * H / math.tan(math.radians(FOVY / 2))
    with open(os.path.join(scan, "cameras.txt"), "w") as f:
        f.write("# Camera list with one line of data per camera:\n#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
                "# Number of cameras: 1\n1 OPENCV %d %d %.6f %.6f %.1f %.1f 0.01 -0.02 0.0 0.0\n" % (W, H, fy * 1.01, fy, W / 2, H / 2))
    instances = ["advil_liqui_gels", "aunt_jemima_original_syrup", "bumblebee_albacore", "cholula_chipotle_hot_sauce",
                 "coca_cola_glass_bottle", "crest_complete_minty_fresh", "crystal_hot_sauce", "expo_marker_red",
                 "hersheys_bar", "honey_bunches_of_oats_honey_roasted", "honey_bunches_of_oats_with_almonds",
                 "hunts_sauce"]
    with open(os.path.join(root, "instance_id_map.txt"), "w") as f:  # ids 1.. in name order, as AVD's
        for k, name in enumerate(instances):
            f.write("%s %d\n" % (name, k + 1))
    with open(os.path.join(scan, "present_instance_names.txt"), "w") as f:
        f.write("coca_cola_glass_bottle\nhoney_bunches_of_oats_honey_roasted\n")
    return scan, names, poses


shipped = os.path.join(work, "avd")
scan, names, poses = write_shipped_scan(shipped)

# ------------------------------------------------------------------ 2. import
# Target images of the five cross-scene categories (the authors' test tasks name images so).
targets = {HOME: {"Table": [names[3 * VIEWS] + ".jpg"], "Exit": [names[19 * VIEWS + 6] + ".jpg"],
                  "Couch": [names[10 * VIEWS + 3] + ".jpg", names[10 * VIEWS + 4] + ".jpg"],
                  "Refrigerator": [names[4 * VIEWS + 9] + ".jpg"], "Sink": [names[15 * VIEWS] + ".jpg"]}}
with open(os.path.join(work, "targets.json"), "w") as f:
    json.dump(targets, f)
out = run("scenes", "import-avd", scan, "--out", os.path.join(work, "data"), "--size", "64", "--square",
          "--targets", os.path.join(work, "targets.json")).stdout
n = COLS * ROWS * VIEWS
assert "%d of %d images with views" % (n, n) in out and "at %d locations (12 views each)" % (COLS * ROWS) in out, out
with h5py.File(os.path.join(work, "data", HOME + ".h5"), "r") as f:
    got = [s.decode() for s in f["states/name"][:]]
    assert got == names, got[:3]
    assert int(f.attrs["views"]) == 12 and f.attrs["source"] == "avd"
    assert abs(float(f.attrs["fov_deg"]) - FOVY) < 1e-6, f.attrs["fov_deg"]
    assert f["views/depth"].shape == (n, 64, 64) and f["states/has_view"][:].all()
    assert abs(f["views/depth"][5, 10, 10] - (1000 + 25) / 1000) < 1e-6
    pos, head, node = f["states/position"][:], f["states/heading"][:], f["states/node"][:]
    for i, nm in enumerate(names):
        x, y, z, hd, li = poses[nm]
        assert np.allclose(pos[i], [x, y, z], atol=1e-9), (i, pos[i], (x, y, z))
        assert abs(head[i] - hd) < 1e-6 and node[i] == li
    node_pos = f["nodes/position"][:]
    for li in range(COLS * ROWS):
        assert np.allclose(node_pos[li], pos[node == li, :2].mean(axis=0), atol=1e-12)
    spread = max(np.linalg.norm(pos[node == li, :2] - node_pos[li], axis=1).max() for li in range(COLS * ROWS))
    assert 0.03 < spread < 0.12, spread
    cats = dict(zip(f["objects/id"][:], (c.decode() for c in f["objects/category"][:])))
    assert cats[5] == "coca_cola_glass_bottle" and cats[10] == "honey_bunches_of_oats_honey_roasted", cats
    assert {"Table", "Exit", "Couch", "Refrigerator", "Sink"} <= set(cats.values())
print("ok: a scan as AVD ships it imports with all %d views, names without .jpg, exact poses, instances" % n)

# A missing image fails naming it; nothing is written.
broken = os.path.join(work, "broken", HOME)
shutil.copytree(scan, broken)
shutil.copy(os.path.join(shipped, "instance_id_map.txt"), os.path.join(work, "broken"))
os.remove(os.path.join(broken, "jpg_rgb", names[17] + ".jpg"))
r = run("scenes", "import-avd", broken, "--out", os.path.join(work, "broken_out"), ok=False)
assert r.returncode == 1 and "jpg_rgb: %d of %d images found; missing %s.jpg" % (n - 1, n, names[17]) in r.stderr, r.stderr
assert not os.path.exists(os.path.join(work, "broken_out", HOME + ".h5"))

# ------------------------------------------------------------------ 3. test-only split, oracle SPL
data = os.path.join(work, "data")
run("split", "make", data, "--train", "0", "--test", "1", "--out", os.path.join(work, "test_only.json"))
split = json.load(open(os.path.join(work, "test_only.json")))
assert split["train"] == [] and split["test"] == [HOME], split
bench = os.path.join(work, "bench")
run("bench", "--data", data, "--split", os.path.join(work, "test_only.json"), "--agent", "random", "--agent", "oracle",
    "--tasks-per-group", "30", "--out", bench)
table = open(os.path.join(bench, "table.md")).read()
assert "| Oracle (fewest actions) | 100.0 / 100.0 |" in table, table
# Rotation-only tasks (L = 0) and tasks across locations: the oracle's metric SPL is 1.
with h5py.File(os.path.join(data, HOME + ".h5"), "r") as f:
    scene_hash = f.attrs["scene_hash"]
tasks = [{"scene": HOME, "group": "turn", "start": li * VIEWS, "target": li * VIEWS + 6} for li in range(5)]
tasks += [{"scene": HOME, "group": "move", "start": 0, "target": 19 * VIEWS + 3}]
json.dump({"scene_hash": {HOME: scene_hash}, "tasks": tasks}, open(os.path.join(work, "tasks.json"), "w"))
run("bench", "--data", data, "--split", os.path.join(work, "test_only.json"), "--agent", "oracle",
    "--tasks", os.path.join(work, "tasks.json"), "--out", os.path.join(work, "bench_turn"))
results = json.load(open(os.path.join(work, "bench_turn", "results.json")))
episodes = [e for a in results["agents"] for e in a["episodes"]] if "agents" in results else results["episodes"]
turns = [e for e in episodes if e["group"] == "turn"]
assert turns and all(e["success"] and e["geodesic_m"] == 0 and e["path_m"] == 0 for e in turns), turns[:1]
table = open(os.path.join(work, "bench_turn", "table.md")).read()
assert table.count("| Oracle (fewest actions) | 100.0 / 100.0 |") >= 1, table
print("ok: a test-only split of the scan benchmarks random and oracle; oracle metric SPL 1 (L = 0 included)")

# ------------------------------------------------------------------ 4. NeoNav with 6 of 12 views
run("split", "make", data, "--train", "1", "--test", "0", "--targets-per-scene", "5", "--out", os.path.join(work, "train.json"))
r = run("train", "--data", data, "--split", os.path.join(work, "train.json"), "--views", "5", "--out",
        os.path.join(work, "run5"), ok=False)
assert r.returncode == 1 and "12 views per node cannot feed a model of 5 views" in r.stderr, r.stderr
run("train", "--data", data, "--split", os.path.join(work, "train.json"), "--views", "6", "--preset", "cpu",
    "--epochs1", "1", "--epochs2", "1", "--optimizer", "adam", "--out", os.path.join(work, "run6"))
config = json.load(open(os.path.join(work, "run6", "run.json")))
assert json.dumps(config).count('"views": 6') >= 1, config
run("bench", "--data", data, "--split", os.path.join(work, "test_only.json"), "--agent", "neonav:" + os.path.join(work, "run6"),
    "--tasks", os.path.join(work, "tasks.json"), "--out", os.path.join(work, "bench_neonav"))
assert "NeoNav" in open(os.path.join(work, "bench_neonav", "table.md")).read()
print("ok: NeoNav trained with 6 of the scan's 12 views runs on a test-only split; 5 views are refused")

# ------------------------------------------------------------------ 5. AVD's loaders read the export
export = os.path.join(work, "export")
run("export", data, "--format", "avd", "--out", export)
scene_name = "Home_001_1"
root = export
images_dir, annotation_filename = "jpg_rgb", "annotations.json"

# active_vision_dataset.AVD: _check_integrity, then image names from jpg_rgb/, sorted; the scan
# folder from the name's digits; PIL images; boxes from annotations[image_name].
assert os.path.isdir(os.path.join(root, scene_name, images_dir))
assert os.path.isfile(os.path.join(root, scene_name, annotation_filename))
image_names = sorted(os.listdir(os.path.join(root, scene_name, images_dir)))
assert len(image_names) == n
with open(os.path.join(root, scene_name, annotation_filename)) as fa:
    annotations = json.load(fa)
for image_name_ in image_names[:40]:
    scene_type = "Home" if image_name_[0] == "0" else "Office"
    assert scene_type + "_" + image_name_[1:4] + "_" + image_name_[4] == scene_name
    img = np.asarray(Image.open(os.path.join(root, scene_name, images_dir, image_name_)))
    assert img.shape == (64, 64, 3)
    for box in annotations[image_name_]["bounding_boxes"]:
        crop = img[box[1]:box[3], box[0]:box[2], :]   # AVD's classification crop
        assert crop.size > 0 and 1 <= box[5] <= 4
# The gym environment: next image index from the name (int(name[5:11]), 1-based in sorted order).
for k, image_name_ in enumerate(image_names[:40]):
    assert int(image_name_[5:11]) == k + 1

# visualizations.vis_camera_pos_dirs: positional fields, scale multiplies world_pos to mm.
mat = scipy.io.loadmat(os.path.join(root, scene_name, "image_structs.mat"))
scale = mat["scale"][0][0]
cameras = mat["image_structs"][0]
# cognitive_planning's read_all_poses: fields by name, image names without their ".jpg".
xyz = mat["image_structs"]["world_pos"]
mat_names = [nm[0][:-4] for nm in mat["image_structs"]["image_name"][0]]
rot = mat["image_structs"]["R"][0]
assert len(mat_names) == xyz.shape[1] == n and all(rot[i].shape == (3, 3) for i in range(n))

# The NeoNav authors' environment: ".jpg" stripped from the whole file, links by action name,
# depth as name[:-1] + "3" in high_res_depth/, mm / 1000.
with open(os.path.join(root, scene_name, annotation_filename)) as fa:
    graph = json.loads(fa.read().replace(".jpg", ""))
actions = ["forward", "backward", "left", "right", "rotate_ccw", "rotate_cw"]

# The gym environment's instances: the root's map, names present in the scan.
id_to_name = {}
for line in open(os.path.join(root, "instance_id_map.txt")):
    line = str.split(line)
    id_to_name[int(line[1])] = line[0]
name_to_id = {v: k for k, v in id_to_name.items()}
present = [name_to_id[line.split()[0]] for line in open(os.path.join(root, scene_name, "present_instance_names.txt"))]
assert sorted(id_to_name) == list(range(1, len(id_to_name) + 1))
assert sorted(id_to_name.values()) == [id_to_name[i] for i in sorted(id_to_name)]  # ids in name order

# COLMAP's camera list.
cam = [l.split() for l in open(os.path.join(root, scene_name, "cameras.txt")) if not l.startswith("#")][0]
assert cam[1] == "PINHOLE" and int(cam[2]) == 64 and int(cam[3]) == 64
fovy = 2 * math.degrees(math.atan(0.5 * int(cam[3]) / float(cam[5])))

with h5py.File(os.path.join(data, HOME + ".h5"), "r") as f:
    pos, head, nxt = f["states/position"][:], f["states/heading"][:], f["graph/next"][:]
    depth, rgb = f["views/depth"][:], f["views/rgb"][:]
    vis_state, vis_object, vis_box = f["visibility/state"][:], f["visibility/object"][:], f["visibility/box"][:]
    objects = dict(zip(f["objects/id"][:], (c.decode() for c in f["objects/category"][:])))
    assert abs(fovy - float(f.attrs["fov_deg"])) < 1e-6
index = {nm: i for i, nm in enumerate(mat_names)}
for i, camera in enumerate(cameras):
    assert camera[0][0] == image_names[i]
    world_pos = camera[3].ravel() * scale / 1000   # m, AVD's frame
    assert np.allclose([world_pos[0], world_pos[2], -world_pos[1]], pos[i], atol=1e-9)
    direction = camera[4].ravel()
    assert abs(math.degrees(math.atan2(direction[2], direction[0])) % 360 - head[i]) < 1e-6
    entry = graph[mat_names[i]]
    for a, key in enumerate(actions):
        assert (entry[key] == "") == (nxt[i, a] < 0) and (entry[key] == "" or index[entry[key]] == nxt[i, a]), (i, key)
    d = np.asarray(Image.open(os.path.join(root, scene_name, "high_res_depth", mat_names[i][:-1] + "3" + ".png")))
    assert d.shape == (64, 64) and np.abs(d / 1000.0 - depth[i]).max() <= 0.0005 + 1e-6
    img = np.asarray(Image.open(os.path.join(root, scene_name, images_dir, image_names[i])))
    assert np.abs(img.astype(int) - rgb[i]).mean() < 8
# Every box of the dataset, under the instance's AVD id, in the scan's present instances.
boxes = [(index[k[:-4]], tuple(b[:4]), b[4]) for k, v in annotations.items() for b in v["bounding_boxes"]]
assert len(boxes) == len(vis_state)
ours = sorted((int(s), tuple(int(v) for v in box), objects[obj]) for s, obj, box in zip(vis_state, vis_object, vis_box))
theirs = sorted((s, box, id_to_name[avd_id]) for s, box, avd_id in boxes)
for (s, box, category), (s2, box2, instance) in zip(ours, theirs):
    assert s == s2 and box == box2 and name_to_id[instance] in present, ((s, box), (s2, box2))
    assert instance.startswith(category.lower() + "_"), (instance, category)
print("ok: AVD's loaders (data_loading, visualizations, gym env), cognitive_planning's, NeoNav's and COLMAP's "
      "reading logic read the export: %d images, poses, graph, depth, boxes, instances" % n)
