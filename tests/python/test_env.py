#!/usr/bin/env python3
"""mjnav.VectorEnv and mjnav.Env (python/mjnav/env.py) against their contract: shapes and
dtypes, the spaces' contains() on every observation, the views against the dataset's own arrays
(read through mjnav.Dataset, checked against h5py in test_dataset.py), next-step autoreset,
seeding, the shaped reward summed over every episode against the paper's formula with geodesics
computed here (Dijkstra), the CLI oracle's episodes replayed through Env, the CLI random walk's
episodes from VectorEnv with bench's rule (probabilities, seeded draws), bad actions, a missing
file with the CLI's message, closing twice, and memory over 1,000 create/close cycles.

Usage: test_env.py MJNAV_EXECUTABLE BUILD_PYTHON_DIR WORK_DIR"""
import gc
import heapq
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np

import houses

mjnav_exe, package_dir, work = sys.argv[1], sys.argv[2], sys.argv[3]
mjnav = houses.import_mjnav(package_dir)
houses.make_houses(mjnav_exe, work)
data_dir, split_file = f"{work}/data", f"{work}/split.json"
split = mjnav.Split(split_file)
test_data = mjnav.Dataset(f"{data_dir}/{split.test[0]}.h5")
MOVES = 4  # move_forward, move_back, move_left, move_right translate; the turns stay


def raises(call, *needles):
    """`call()` raises mjnav.Error whose message holds every needle; returns the message."""
    try:
        call()
    except mjnav.Error as e:
        for needle in needles:
            assert needle in str(e), (needle, str(e))
        return str(e)
    raise AssertionError(f"no error; expected one with {needles}")


def node_views(d, state, k):
    """The K views at `state`'s node from its heading: rotate_ccw (action 4) steps, every K-th."""
    stride, views, s = d.views_per_node // k, [state], state
    for i in range(1, d.views_per_node):
        s = int(d.next[s][4])
        if i % stride == 0:
            views.append(s)
    return views


def geodesic_to(d, target_state):
    """Metres from every node to the target's node along translations (Dijkstra, reversed edges)."""
    into = {}
    for s in range(d.num_states):
        for a in range(MOVES):
            t = int(d.next[s][a])
            if t >= 0:
                into.setdefault(int(d.nodes[t]), set()).add(int(d.nodes[s]))
    goal = int(d.nodes[target_state])
    dist = {goal: 0.0}
    queue = [(0.0, goal)]
    while queue:
        g, n = heapq.heappop(queue)
        if g > dist[n]:
            continue
        for m in into.get(n, ()):
            step = float(np.linalg.norm(d.node_positions[m] - d.node_positions[n]))
            if g + step < dist.get(m, math.inf):
                dist[m] = g + step
                heapq.heappush(queue, (g + step, m))
    return dist


# Shapes, dtypes, spaces and the observations against the dataset, for every modality.
for observations, keys in [("depth", {"depth", "target_depth"}), ("rgb", {"rgb", "target_rgb"}),
                           ("rgbd", {"rgb", "depth", "target_rgb", "target_depth"}),
                           ("semantic", {"semantic", "target_semantic"})]:
    envs = mjnav.VectorEnv(data_dir, split_file, num_envs=5, observations=observations, tasks_per_group=10, seed=1)
    n, k, h, w = 5, test_data.views_per_node, test_data.height, test_data.width
    assert envs.num_envs == n and envs.single_action_space.n == 7 and envs.action_space.shape == (n,)
    assert set(envs.single_observation_space.keys()) == keys | {"prev_action"}
    obs, info = envs.reset(seed=0)
    assert set(obs) == keys | {"prev_action"}, obs.keys()
    shapes = {"depth": ((n, k, h, w), np.float32), "rgb": ((n, k, h, w, 3), np.uint8),
              "semantic": ((n, k, h, w), np.int32)}
    for key in keys:
        shape, dtype = shapes[key.replace("target_", "")]
        if key.startswith("target_"):
            shape = (shape[0],) + shape[2:]
        assert obs[key].shape == shape and obs[key].dtype == dtype, (key, obs[key].shape, obs[key].dtype)
    assert obs["prev_action"].dtype == np.int64 and list(obs["prev_action"]) == [-1] * n
    for t in range(60):
        assert envs.observation_space.contains(obs), t
        for e in range(n):
            one = {key: value[e] for key, value in obs.items()}
            assert envs.single_observation_space.contains(one), (t, e)
            views = node_views(test_data, int(info["state"][e]), k)
            for modality in ("depth", "rgb", "semantic"):
                if modality in obs:
                    stored = getattr(test_data, modality)
                    assert np.array_equal(obs[modality][e], stored[views]), (t, e, modality)
                    assert np.array_equal(obs["target_" + modality][e], stored[int(info["target"][e])])
        actions = envs.action_space.sample()
        assert envs.action_space.contains(actions)
        obs, reward, terminated, truncated, info = envs.step(actions)
        assert reward.shape == (n,) and reward.dtype == np.float64
        assert terminated.dtype == np.bool_ and truncated.dtype == np.bool_
        assert info["optimal_actions"].shape == (n, 7) and info["action_mask"].dtype == np.bool_
    envs.close()

# The semantic suite: the goal is a category label, no target image; the expert gets there.
envs = mjnav.VectorEnv(data_dir, split_file, num_envs=4, suite="semantic", tasks_per_group=5)
assert set(envs.single_observation_space.keys()) == {"depth", "goal_label", "prev_action"}
assert envs.single_observation_space["goal_label"].n == len(envs.goal_labels) == 5
obs, info = envs.reset(seed=1)
successes, ended = 0, np.zeros(4, dtype=bool)
for t in range(200):
    assert envs.observation_space.contains(obs)
    for e in range(4):
        assert obs["goal_label"][e] == envs.task(int(info["task"][e]))["goal_label"] >= 0
    obs, reward, terminated, truncated, info = envs.step(
        np.array([np.flatnonzero(o)[0] if o.any() else 0 for o in info["optimal_actions"]]))
    assert not truncated[~ended].any()
    successes += int((info["success"] & ~ended).sum())
    assert (info["success"][~ended] == terminated[~ended]).all()
    ended = terminated | truncated
assert successes > 10, successes
envs.close()

# Fewer views per observation: K = 2 takes views 0 and 2 of the four.
envs = mjnav.VectorEnv(data_dir, split_file, num_envs=2, views=2, tasks_per_group=10)
obs, info = envs.reset()
assert obs["depth"].shape[1] == 2
assert np.array_equal(obs["depth"][0], test_data.depth[node_views(test_data, int(info["state"][0]), 2)])
raises(lambda: mjnav.VectorEnv(data_dir, split_file, views=3), "4 views per node cannot feed a model of 3 views")
envs.close()

# Autoreset (next step), the shaped reward against the formula, and seeding.
REWARD = dict(progress=1.0, step=-0.01, collision=-0.2, success=10.0)
for stop in (True, False):
    envs = mjnav.VectorEnv(data_dir, split_file, num_envs=8, stop=stop, max_steps=30, tasks_per_group=10, seed=2,
                           reward=REWARD)
    geodesics = {}
    obs, info = envs.reset(seed=5)
    running = [dict(sum=0.0, steps=0, collisions=0, start=int(info["state"][e]), target=int(info["target"][e]))
               for e in range(8)]
    ended = np.zeros(8, dtype=bool)
    checked = 0
    rng = np.random.default_rng(stop)
    for t in range(400):
        # Half the time the expert's action (so episodes succeed), else a uniform one.
        expert = np.array([rng.choice(np.flatnonzero(m)) if m.any() else 6 for m in info["optimal_actions"]])
        actions = np.where(rng.random(8) < 0.5, expert, rng.integers(0, 7, 8))
        obs, reward, terminated, truncated, info = envs.step(actions)
        for e in range(8):
            if ended[e]:  # the step after an end: the action ignored, the next task begun
                assert info["episode_start"][e] and reward[e] == 0 and not terminated[e] and not truncated[e]
                assert info["step"][e] == 0 and obs["prev_action"][e] == -1
                running[e] = dict(sum=0.0, steps=0, collisions=0, start=int(info["state"][e]),
                                  target=int(info["target"][e]))
                continue
            r = running[e]
            r["sum"] += reward[e]
            r["steps"] += 1
            r["collisions"] += int(info["collision"][e])
            assert info["step"][e] == r["steps"] and obs["prev_action"][e] == actions[e]
            if terminated[e] or truncated[e]:
                assert terminated[e] != truncated[e]
                assert not truncated[e] or r["steps"] == 30
                key = r["target"]
                if key not in geodesics:
                    geodesics[key] = geodesic_to(test_data, key)
                g = geodesics[key]
                g0, g1 = g[int(test_data.nodes[r["start"]])], g[int(test_data.nodes[int(info["state"][e])])]
                formula = (g0 - g1) + r["steps"] * REWARD["step"] + r["collisions"] * REWARD["collision"] + \
                    REWARD["success"] * bool(info["success"][e])
                assert abs(r["sum"] - formula) < 1e-9, (r, formula)
                assert abs(info["shortest_m"][e] - g0) < 1e-9 and abs(info["geodesic_m"][e] - g1) < 1e-9
                if info["success"][e]:
                    assert terminated[e] and (info["stopped"][e] or not stop)
                    spl = info["shortest_m"][e] / max(info["shortest_m"][e], info["path_m"][e])
                    assert abs(info["spl"][e] - spl) < 1e-12
                checked += 1
        ended = terminated | truncated
    assert checked > 40, checked
    envs.close()


def rollout(env_seed, reset_seed, steps=50):
    envs = mjnav.VectorEnv(data_dir, split_file, num_envs=3, tasks_per_group=10, seed=env_seed)
    obs, info = envs.reset(seed=reset_seed)
    tasks, depth = [list(info["task"])], [obs["depth"].copy()]
    for t in range(steps):
        obs, _, _, _, info = envs.step(np.full(3, t % 6))
        tasks.append(list(info["task"]))
        depth.append(obs["depth"].copy())
    envs.close()
    return tasks, np.stack(depth)


a, b, c = rollout(1, 4), rollout(1, 4), rollout(1, 5)
assert a[0] == b[0] and np.array_equal(a[1], b[1])
assert a[0][0] != c[0][0]

# Arrays a caller still holds (or a view of, or a tensor over) are never rewritten: a step reuses
# only the memory of arrays nobody holds any more.
envs = mjnav.VectorEnv(data_dir, split_file, num_envs=3, tasks_per_group=10)
obs, info = envs.reset(seed=0)
held = [obs["depth"], obs["target_depth"], info["state"], info["optimal_actions"]]
copies = [h.copy() for h in held]
for t in range(12):
    later, *_ = envs.step(np.full(3, t % 6))
    if t == 3:
        view, view_copy = later["depth"][1], later["depth"][1].copy()
    distinct = later["depth"]  # only the arrays of the step before the last are free
assert all(np.array_equal(h, c) for h, c in zip(held, copies))
assert np.array_equal(view, view_copy)
assert len({id(a) for a in (held[0], view.base, distinct)}) == 3
envs.close()

# The CLI oracle's episodes through Env: the same tasks (its tasks.json, in order) and actions
# give the states, success, path and geodesic the bench recorded.
houses.run(mjnav_exe, "bench", "--data", data_dir, "--split", split_file, "--agent", "oracle", "--tasks-per-group", "8",
           "--seed", "3", "--maps", "0", "--out", f"{work}/oracle")
record = json.load(open(f"{work}/oracle/results.json"))["agents"][0]["episodes"]
env = mjnav.Env(data_dir, split_file, tasks=f"{work}/oracle/tasks.json", shuffle=False)
for i, episode in enumerate(record):
    obs, info = env.reset()
    assert info["task"] == i and info["state"] == episode["states"][0]
    for a in episode["actions"]:
        assert info["optimal_actions"][6] or info["optimal_actions"][a]  # the oracle's way is the expert's
        obs, reward, terminated, truncated, info = env.step(a)
        assert env.observation_space.contains(obs)
    assert terminated and info["success"] == episode["success"] and info["state"] == episode["states"][-1]
    assert abs(info["path_m"] - episode["path_m"]) < 1e-12 and abs(info["shortest_m"] - episode["geodesic_m"]) < 1e-12
    assert isinstance(reward, float) and isinstance(terminated, bool)
raises(lambda: env.step(0), "the episode has ended; call reset()")

# The CLI random walk's episodes from VectorEnv with bench's rule: uniform probabilities drawn
# from each episode's seeded stream, a colliding draw drawn again.
houses.run(mjnav_exe, "bench", "--data", data_dir, "--split", split_file, "--agent", "random", "--tasks-per-group",
           "8", "--seed", "3", "--maps", "0", "--out", f"{work}/random")
record = json.load(open(f"{work}/random/results.json"))["agents"][0]["episodes"]
walk = mjnav.VectorEnv(data_dir, split_file, num_envs=1, tasks=f"{work}/random/tasks.json", shuffle=False, seed=3,
                       stochastic=True)
obs, info = walk.reset()
uniform = np.full((1, 7), 1 / 7, dtype=np.float32)
for i, episode in enumerate(record):
    actions, states, collisions = [], [int(info["state"][0])], 0
    while True:
        obs, reward, terminated, truncated, info = walk.step(uniform)
        actions.append(int(obs["prev_action"][0]))
        states.append(int(info["state"][0]))
        if terminated[0] or truncated[0]:
            break
    assert (actions, states) == (episode["actions"], episode["states"]), i
    assert info["collisions"][0] == episode["collisions"] and info["success"][0] == episode["success"], i
    assert abs(info["path_m"][0] - episode["path_m"]) < 1e-12
    obs, _, _, _, info = walk.step(uniform)  # the autoreset step
assert sum(e["collisions"] for e in record) > 0
walk.close()

# Bad actions: out of range, wrong shape, NaN, not integers.
envs = mjnav.VectorEnv(data_dir, split_file, num_envs=3, tasks_per_group=10)
raises(lambda: envs.step(np.zeros(3, int)), "call reset() first")
envs.reset()
raises(lambda: envs.step(np.array([0, 7, 0])), "action 7 for environment 1 is not in 0..6")
raises(lambda: envs.step(np.array([-1, 0, 0])), "action -1 for environment 0")
raises(lambda: envs.step(np.zeros(4, int)), "expected an array of shape (3,)")
raises(lambda: envs.step(np.zeros((3, 1), int)), "expected an array of shape (3,)")
raises(lambda: envs.step(np.array([0.0, math.nan, 1.0])), "action nan for environment 1 is not an integer")
raises(lambda: envs.step(np.array([0.5, 0, 1])), "action 0.5 for environment 0")
raises(lambda: envs.step(["a", "b", "c"]), "expected integers")
raises(lambda: envs.step(np.zeros((3, 7), np.float32)), "the probabilities for environment 0 are all 0")
raises(lambda: envs.step(np.full((3, 7), np.nan, np.float32)), "probability nan of action 0 for environment 0")
raises(lambda: envs.reset(options={"x": 1}), "options")
obs, *_ = envs.step(np.array([0.0, 1.0, 2.0]))  # floats holding integers are taken
env.reset()
raises(lambda: env.step(7), "action 7 for environment 0 is not in 0..6")
raises(lambda: mjnav.VectorEnv(data_dir, split_file, num_envs=0), "num_envs: must be in [1, 65536], got 0")
raises(lambda: mjnav.VectorEnv(data_dir, split_file, max_steps=0), "max_steps", "[1, 100000]")
raises(lambda: mjnav.VectorEnv(data_dir, split_file, reward={"bonus": 1.0}), "reward", "bonus")
raises(lambda: mjnav.VectorEnv(data_dir, split_file, reward={"step": math.nan}), "reward: step")
raises(lambda: mjnav.VectorEnv(data_dir, split_file, observations="sound"), "observations: unknown modality 'sound'")
raises(lambda: mjnav.VectorEnv(data_dir, split_file, suite="nowhere"), "suite", "nowhere")

# A missing file: the message `mjnav bench` prints.
for flag, bad in [("split", f"{work}/missing.json"), ("tasks", f"{work}/missing_tasks.json")]:
    kwargs = {"split": bad} if flag == "split" else {"tasks": bad}
    message = raises(lambda: mjnav.VectorEnv(data_dir, kwargs.get("split", split_file), tasks=kwargs.get("tasks")), bad)
    cli = subprocess.run([mjnav_exe, "bench", "--data", data_dir, "--split", kwargs.get("split", split_file),
                          *(["--tasks", bad] if flag == "tasks" else []), "--agent", "random", "--out",
                          f"{work}/never"], capture_output=True, text=True, timeout=60)
    assert cli.returncode != 0 and cli.stderr.strip() == "mjnav: error: " + message, (cli.stderr, message)
    assert not os.path.exists(f"{work}/never")

# Closing: twice is fine, a closed environment refuses to step.
envs.close()
envs.close()
assert envs.closed
raises(lambda: envs.step(np.zeros(3, int)), "the environment is closed")
with mjnav.Env(data_dir, split_file, tasks_per_group=5) as one:
    one.reset()
assert one.closed


# Many environments created and dropped do not leak: resident memory flat over 1,000 cycles.
def resident_mb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6


def cycle(k):
    envs = mjnav.VectorEnv(data_dir, split_file, num_envs=4, tasks=f"{work}/oracle/tasks.json", seed=k)
    envs.reset(seed=k)
    envs.step(np.full(4, k % 7))
    if k % 2:
        envs.close()  # the others are dropped without close()


for k in range(30):  # the allocator's arenas settle first
    cycle(k)
gc.collect()
before = resident_mb()
for k in range(1000):
    cycle(k)
gc.collect()
grown = resident_mb() - before
assert grown < 8, f"resident memory grew {grown:.1f} MB over 1,000 environments"

shutil.rmtree(work)
print(f"python env: ok ({checked} episodes' rewards by the formula; resident memory {grown:+.1f} MB over 1,000 "
      "create/close cycles)")
