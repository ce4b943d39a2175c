#!/usr/bin/python3
"""THOR-h5 and Habitat exports, read by faithful Python copies of the readers that load them.

usage: thor_habitat.py MJNAV WORK_DIR

- THOR-h5 with --actions zhu and --encoder RUN: Zhu et al.'s THORDiscreteEnvironment
  (icra2017-visual-navigation, scene_loader.py): transition_graph[state][action] with their four
  actions, shortest_path_distances to the terminal, resnet_feature[state][k] tiled over the
  history; AI2-THOR's rotation (clockwise from +z, location = (x, z)).
- Habitat: habitat-lab's PointNavDatasetV1.from_json and ObjectNavDatasetV1.from_json (goals of
  ObjectNav episodes from goals_by_category[basename(scene_id) + "_" + category], every class
  built with its exact fields, so an unknown or missing key fails as it does there).
- scenes export-mesh --format glb: a glTF 2 binary read by the specification (header, JSON and BIN
  chunks, accessors), y up, holding every navigable position; the episodes' scene_id points at it.
"""

import dataclasses
import gzip
import json
import math
import os
import random
import shutil
import struct
import subprocess
import sys
from typing import Any, List, Optional

import h5py
import numpy as np

mjnav, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)


def run(*args):
    r = subprocess.run([mjnav] + [str(a) for a in args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("mjnav %s failed:\n%s" % (" ".join(map(str, args)), r.stderr[-3000:]))
    return r.stdout


W = lambda *p: os.path.join(work, *p)
run("scenes", "generate", "--out", W("scenes"), "--count", "2", "--seed", "5", "--catalog", "primitives")
scenes = sorted(os.listdir(W("scenes")))
run("render", *[W("scenes", s) for s in scenes], "--out", W("data"), "--size", "64")
run("split", "make", W("data"), "--train", "1", "--test", "1", "--targets-per-scene", "4", "--out", W("split.json"))
split = json.load(open(W("split.json")))
run("train", "--data", W("data"), "--split", W("split.json"), "--preset", "cpu", "--epochs1", "1", "--epochs2", "1",
    "--optimizer", "adam", "--out", W("run"))

# ------------------------------------------------------------------ THOR-h5, Zhu et al.'s loader
run("export", W("data"), "--format", "thor-h5", "--actions", "zhu", "--encoder", W("run"), "--out", W("thor"))
HISTORY_LENGTH, ACTION_SIZE = 4, 4


class THORDiscreteEnvironment:
    """scene_loader.py, reduced to what reads the file."""

    def __init__(self, config):
        self.n_feat_per_locaiton = config.get("n_feat_per_locaiton", 1)
        self.terminal_state_id = config.get("terminal_state_id", 0)
        self.h5_file = h5py.File(config["h5_file_path"], "r")
        self.locations = self.h5_file["location"][()]
        self.rotations = self.h5_file["rotation"][()]
        self.n_locations = self.locations.shape[0]
        self.terminals = np.zeros(self.n_locations)
        self.terminals[self.terminal_state_id] = 1
        self.terminal_states, = np.where(self.terminals)
        self.transition_graph = self.h5_file["graph"][()]
        self.shortest_path_distances = self.h5_file["shortest_path_distance"][()]
        self.history_length = HISTORY_LENGTH
        self.s_t = np.zeros([2048, self.history_length])
        self.s_target = self._tiled_state(self.terminal_state_id)
        self.reset()

    def reset(self):
        while True:
            k = random.randrange(self.n_locations)
            min_d = np.inf
            for t_state in self.terminal_states:
                min_d = min(min_d, self.shortest_path_distances[k][t_state])
            if min_d > 0:
                break
        self.current_state_id = k
        self.s_t = self._tiled_state(self.current_state_id)
        self.terminal = False
        self.collided = False

    def step(self, action):
        assert not self.terminal, "step() called in terminal state"
        k = self.current_state_id
        if self.transition_graph[k][action] != -1:
            self.current_state_id = self.transition_graph[k][action]
            self.terminal = bool(self.terminals[self.current_state_id])
            self.collided = False
        else:
            self.terminal = False
            self.collided = True
        self.s_t1 = np.append(self.s_t[:, 1:], self.state, axis=1)
        self.s_t = self.s_t1

    def _tiled_state(self, state_id):
        k = random.randrange(self.n_feat_per_locaiton)
        f = self.h5_file["resnet_feature"][state_id][k][:, np.newaxis]
        return np.tile(f, (1, self.history_length))

    @property
    def state(self):
        k = random.randrange(self.n_feat_per_locaiton)
        return self.h5_file["resnet_feature"][self.current_state_id][k][:, np.newaxis]

    @property
    def observation(self):
        return self.h5_file["observation"][self.current_state_id]


random.seed(0)
scene = split["train"][0]
with h5py.File(W("data", scene + ".h5"), "r") as f:
    nxt, heading, position, rgb = f["graph/next"][:], f["states/heading"][:], f["states/position"][:], f["views/rgb"][:]
    k_views = int(f.attrs["views"])
target = int(split["targets"][scene][0]["state"])
env = THORDiscreteEnvironment({"h5_file_path": W("thor", scene + ".h5"), "terminal_state_id": target,
                               "n_feat_per_locaiton": h5py.File(W("thor", scene + ".h5"), "r")["resnet_feature"].shape[1]})
n = env.n_locations
assert env.transition_graph.shape == (n, ACTION_SIZE) and env.s_t.shape[1] == HISTORY_LENGTH
feat = env.h5_file["resnet_feature"][()]
assert feat.ndim == 3 and feat.shape[:2] == (n, 1) and np.isfinite(feat).all() and feat.std(axis=0).max() > 0
# Their four actions are our forward, rotate_cw, rotate_ccw, back; AI2-THOR's rotation.
assert (env.transition_graph == nxt[:, [0, 5, 4, 1]]).all()
assert np.allclose(env.rotations, (90.0 - heading) % 360.0)
step = 360.0 / k_views
for s in range(n):
    right = env.transition_graph[s][1]
    assert abs((env.rotations[right] - env.rotations[s] - step) % 360.0) < 1e-9  # RotateRight: clockwise
    ahead = env.transition_graph[s][0]
    if ahead >= 0:  # MoveAhead goes along (sin, cos) of the rotation in (x, z) = location
        d = env.locations[ahead] - env.locations[s]
        th = math.radians(env.rotations[s])
        assert np.dot(d / np.linalg.norm(d), [math.sin(th), math.cos(th)]) > 0.9
assert np.array_equal(env.observation, rgb[env.current_state_id])
# A shortest path by their distances reaches the terminal in exactly that many steps.
for episode in range(5):
    env.reset()
    steps = env.shortest_path_distances[env.current_state_id][target]
    for _ in range(steps):
        k = env.current_state_id
        a = next(a for a in range(ACTION_SIZE) if env.transition_graph[k][a] >= 0 and
                 env.shortest_path_distances[env.transition_graph[k][a]][target] == env.shortest_path_distances[k][target] - 1)
        env.step(a)
    assert env.terminal and env.s_t.shape == (feat.shape[2], HISTORY_LENGTH)
print("ok: Zhu et al.'s scene loader reads the THOR-h5 export (4 actions, AI2-THOR rotations, %d-d features)" % feat.shape[2])


# ------------------------------------------------------------------ Habitat's dataset readers
@dataclasses.dataclass
class AgentState:
    position: List[float]
    rotation: Optional[List[float]] = None


@dataclasses.dataclass
class ObjectViewLocation:
    agent_state: Any
    iou: Optional[float] = None


@dataclasses.dataclass
class NavigationGoal:
    position: List[float]
    radius: Optional[float] = None


@dataclasses.dataclass
class ObjectGoal(NavigationGoal):
    object_id: Any = None
    object_name: Optional[str] = None
    object_name_id: Optional[int] = None
    object_category: Optional[str] = None
    room_id: Optional[str] = None
    room_name: Optional[str] = None
    view_points: Optional[List[Any]] = None


@dataclasses.dataclass
class NavigationEpisode:
    episode_id: str
    scene_id: str
    start_position: List[float]
    start_rotation: List[float]
    info: Optional[dict] = None
    scene_dataset_config: str = "default"
    additional_obj_config_paths: List[str] = dataclasses.field(default_factory=list)
    goals: List[Any] = None
    start_room: Optional[str] = None
    shortest_paths: Optional[List[Any]] = None


@dataclasses.dataclass
class ObjectGoalNavEpisode(NavigationEpisode):
    object_category: Optional[str] = None

    @property
    def goals_key(self):
        return f"{os.path.basename(self.scene_id)}_{self.object_category}"


def pointnav_from_json(json_str, scenes_dir):
    episodes = []
    for episode in json.loads(json_str)["episodes"]:
        episode = NavigationEpisode(**episode)
        for g_index, goal in enumerate(episode.goals):
            episode.goals[g_index] = NavigationGoal(**goal)
        episodes.append(episode)
    return episodes


def objectnav_from_json(json_str, scenes_dir):
    deserialized = json.loads(json_str)
    task_ids = deserialized["category_to_task_category_id"]
    scene_ids = deserialized["category_to_scene_annotation_category_id"]
    assert len(task_ids) == len(scene_ids) and set(task_ids) == set(scene_ids)
    goals_by_category = {}
    for k, v in deserialized["goals_by_category"].items():
        goals = []
        for g in v:
            g = ObjectGoal(**g)
            for vidx, view in enumerate(g.view_points):
                view_location = ObjectViewLocation(**view)
                view_location.agent_state = AgentState(**view_location.agent_state)
                g.view_points[vidx] = view_location
            goals.append(g)
        goals_by_category[k] = goals
    episodes = []
    for i, episode in enumerate(deserialized["episodes"]):
        episode = ObjectGoalNavEpisode(**episode)
        episode.episode_id = str(i)
        episode.goals = goals_by_category[episode.goals_key]
        episodes.append(episode)
    return episodes


def heading_of(rotation):
    x, y, z, w = rotation  # a turn about Habitat's y axis: -z goes to (-sin, -cos)
    theta = 2 * math.atan2(y, w)
    return math.degrees(math.atan2(math.cos(theta), -math.sin(theta))) % 360.0  # ours: (cos h, sin h) = (-sin, cos)


test_scene = split["test"][0]
with h5py.File(W("data", test_scene + ".h5"), "r") as f:
    t_pos, t_head = f["states/position"][:], f["states/heading"][:]
for s in scenes:
    run("scenes", "export-mesh", W("scenes", s), "--format", "glb", "--out", W("habitat", "scenes", s + ".glb"))

# Semantic goals -> ObjectNav. The output folder is created.
run("bench", "--data", W("data"), "--split", W("split.json"), "--agent", "oracle", "--suite", "semantic",
    "--tasks-per-group", "5", "--out", W("bench_semantic"))
run("export-tasks", W("bench_semantic", "tasks.json"), "--data", W("data"), "--split", W("split.json"),
    "--scene-dir", "scenes", "--out", W("habitat", "objectnav", "val", "val.json.gz"))
tasks = json.load(open(W("bench_semantic", "tasks.json")))["tasks"]
episodes = objectnav_from_json(gzip.open(W("habitat", "objectnav", "val", "val.json.gz")).read().decode(), W("habitat"))
assert len(episodes) == len(tasks) > 0
for e, t in zip(episodes, tasks):
    assert os.path.isfile(W("habitat", e.scene_id)), e.scene_id
    assert e.object_category == t["goal"] and e.goals, e
    views = [v for g in e.goals for v in g.view_points]
    assert all(g.object_category == t["goal"] for g in e.goals)
    # The task's target (the goal view nearest the start) is one of the view points.
    tp = t_pos[t["target"]]
    assert any(abs(v.agent_state.position[0] - tp[0]) < 1e-9 and abs(v.agent_state.position[2] + tp[1]) < 1e-9 and
               abs((heading_of(v.agent_state.rotation) - t_head[t["target"]] + 180) % 360 - 180) < 1e-6 for v in views)
    assert e.info["geodesic_distance"] > 0 and e.info["closest_goal_object_id"] in [g.object_id for g in e.goals]
print("ok: habitat-lab's ObjectNavDatasetV1 reads %d semantic episodes, goals with view points" % len(episodes))

# View goals -> PointNav with the goal rotation.
run("bench", "--data", W("data"), "--split", W("split.json"), "--agent", "oracle", "--suite", "reversed",
    "--tasks-per-group", "5", "--out", W("bench_view"))
run("export-tasks", W("bench_view", "tasks.json"), "--data", W("data"), "--split", W("split.json"),
    "--out", W("habitat", "pointnav", "val.json.gz"))
tasks = json.load(open(W("bench_view", "tasks.json")))["tasks"]
episodes = pointnav_from_json(gzip.open(W("habitat", "pointnav", "val.json.gz")).read().decode(), W("habitat"))
assert len(episodes) == len(tasks) > 0
for e, t in zip(episodes, tasks):
    assert os.path.isfile(W("habitat", e.scene_id))
    assert isinstance(e.goals[0], NavigationGoal)
    assert abs((heading_of(e.info["goal_rotation"]) - t_head[t["target"]] + 180) % 360 - 180) < 1e-6
    assert abs((heading_of(e.start_rotation) - t_head[t["start"]] + 180) % 360 - 180) < 1e-6
print("ok: habitat-lab's PointNavDatasetV1 reads %d view-goal episodes with their goal rotations" % len(episodes))


# ------------------------------------------------------------------ glTF binary, by the specification
def read_glb(path):
    data = open(path, "rb").read()
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert magic == 0x46546C67 and version == 2 and length == len(data), (hex(magic), version, length)
    chunk_len, chunk_type = struct.unpack_from("<II", data, 12)
    assert chunk_type == 0x4E4F534A  # JSON
    doc = json.loads(data[20:20 + chunk_len])
    off = 20 + chunk_len
    bin_len, bin_type = struct.unpack_from("<II", data, off)
    assert bin_type == 0x004E4942  # BIN
    return doc, data[off + 8:off + 8 + bin_len]


doc, binary = read_glb(W("habitat", "scenes", test_scene + ".glb"))
assert doc["asset"]["version"] == "2.0"
lo, hi, triangles = np.full(3, np.inf), np.full(3, -np.inf), 0
for mesh in doc["meshes"]:
    for prim in mesh["primitives"]:
        acc = doc["accessors"][prim["attributes"]["POSITION"]]
        view = doc["bufferViews"][acc["bufferView"]]
        start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        xyz = np.frombuffer(binary, np.float32, acc["count"] * 3, start).reshape(-1, 3)
        assert np.allclose(xyz.min(0), acc["min"], atol=1e-5) and np.allclose(xyz.max(0), acc["max"], atol=1e-5)
        lo, hi = np.minimum(lo, xyz.min(0)), np.maximum(hi, xyz.max(0))
        triangles += doc["accessors"][prim["indices"]]["count"] // 3
# y up: the floor at 0, walls a few metres high; every navigable position inside in (x, -z).
assert -0.2 < lo[1] < 0.05 and 2.0 < hi[1] < 5.0, (lo, hi)
assert (t_pos[:, 0] > lo[0]).all() and (t_pos[:, 0] < hi[0]).all()
assert (-t_pos[:, 1] > lo[2]).all() and (-t_pos[:, 1] < hi[2]).all()
print("ok: the glTF binary of %s (%d triangles, y up) holds every navigable position" % (test_scene, triangles))
