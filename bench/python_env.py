#!/usr/bin/env python3
"""The Python environment's speed against the same work in C++ alone, in one run: VectorEnv.step
with 64 environments (steps/s, against the C++ stepping and observation gathering into reused
arrays, no Python), and Env.step's overhead over the C++ step of one environment (microseconds).
Every figure is the best of --repeats, the two measured in turn on the same actions.

  PYTHONPATH=build/python /usr/bin/python3 bench/python_env.py --data results/latest/data \\
      --split results/latest/split.json"""
import argparse
import sys
import time

import numpy as np

try:
    import mjnav
except ImportError:
    sys.exit("bench/python_env.py: no mjnav package; run with PYTHONPATH=build/python (./run.sh build)")


def best_pair(envs, actions, repeats, python_step):
    """The best seconds of the C++ loop and of the Python loop over `actions` [T, N]."""
    cpp, py = [], []
    for _ in range(repeats):
        envs.reset(seed=0)
        cpp.append(envs._time_cpp_steps(actions))
        envs.reset(seed=0)
        t0 = time.perf_counter()
        for a in actions:
            python_step(a)
        py.append(time.perf_counter() - t0)
    return min(cpp), min(py)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--data", required=True, help="dataset folder")
    p.add_argument("--split", required=True, help="split.json")
    p.add_argument("--envs", type=int, default=64, help="environments of the vector environment")
    p.add_argument("--observations", default="depth", help="depth, rgb, rgbd or semantic")
    p.add_argument("--steps", type=int, default=1000, help="vector steps per measurement")
    p.add_argument("--single-steps", type=int, default=20000, help="Env.step calls per measurement")
    p.add_argument("--repeats", type=int, default=3)
    a = p.parse_args()
    rng = np.random.default_rng(0)

    envs = mjnav.VectorEnv(a.data, a.split, num_envs=a.envs, observations=a.observations, stop=False,
                           tasks_per_group=200)
    actions = rng.integers(0, 6, size=(a.steps, a.envs))
    cpp, py = best_pair(envs, actions, a.repeats, envs.step)
    shape = envs.single_observation_space[a.observations.split(",")[0].replace("rgbd", "rgb")].shape
    total = a.steps * a.envs
    print(f"VectorEnv.step, {a.envs} environments, {a.observations} views {shape}: {total / py:,.0f} env steps/s "
          f"({py / a.steps * 1e6:.0f} us per call); the same work in C++ alone: {total / cpp:,.0f} env steps/s; "
          f"ratio {cpp / py:.2f} (target >= 0.80)")
    envs.close()

    # One environment: Env.step against the C++ step of a one-environment core.
    single = mjnav.Env(a.data, a.split, observations=a.observations, stop=False, tasks_per_group=200, max_steps=100000)
    one = mjnav.VectorEnv(a.data, a.split, num_envs=1, observations=a.observations, stop=False, tasks_per_group=200,
                          max_steps=100000)
    moves = rng.integers(0, 6, size=(a.single_steps, 1))
    cpp_one = min(one._time_cpp_steps(moves) for _ in range(a.repeats)) / a.single_steps
    py_one = []
    flat = [int(m) for m in moves[:, 0]]
    for _ in range(a.repeats):
        single.reset(seed=0)
        t0 = time.perf_counter()
        for m in flat:
            _, _, terminated, truncated, _ = single.step(m)
            if terminated or truncated:  # entering a goal region ends an episode (stop off)
                single.reset()
        py_one.append(time.perf_counter() - t0)
    py_one = min(py_one) / a.single_steps
    print(f"Env.step, one environment: {py_one * 1e6:.1f} us per step; the C++ step alone: {cpp_one * 1e6:.1f} us; "
          f"overhead {(py_one - cpp_one) * 1e6:.1f} us (target < 20)")
    single.close()
    one.close()


if __name__ == "__main__":
    main()
