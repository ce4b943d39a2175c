#!/usr/bin/env python3
"""The random walk and the oracle on mjnav.VectorEnv: the oracle takes one of the expert's
optimal actions from info["optimal_actions"] (fewest actions to the goal, stop in its region),
the random walk a uniform action. Prints success rate and SPL of each over the same episodes.

  PYTHONPATH=build/python /usr/bin/python3 examples/python/random_and_oracle.py [--data D --split S]"""
import numpy as np

import example_houses


def score(envs, choose, episodes):
    """Success rate and mean SPL (metric, Habitat's) of the first `episodes` episodes that end."""
    obs, info = envs.reset(seed=0)
    ended = np.zeros(envs.num_envs, dtype=bool)
    results = []
    while len(results) < episodes:
        obs, reward, terminated, truncated, info = envs.step(choose(obs, info))
        done = (terminated | truncated) & ~ended  # ~ended: not the step that begins the next task
        results += [(bool(info["success"][e]), float(info["spl"][e])) for e in np.flatnonzero(done)]
        ended = terminated | truncated
    success, spl = np.array(results[:episodes]).T
    return success.mean(), spl.mean()


def main():
    args = example_houses.arguments(__doc__.splitlines()[0], lambda p: (
        p.add_argument("--suite", default="cross-scene", help="cross-scene, cross-target, reversed, semantic, trained"),
        p.add_argument("--stop", default="on", choices=["on", "off"], help="on: success iff stop in the goal region"),
        p.add_argument("--episodes", type=int, default=200, help="episodes per agent"),
        p.add_argument("--check", action="store_true", help="fail unless the oracle succeeds on every episode")))
    mjnav = example_houses.import_mjnav()
    data, split = example_houses.data_and_split(args)
    envs = mjnav.VectorEnv(data, split, num_envs=16, suite=args.suite, stop=args.stop == "on", tasks_per_group=50,
                           seed=args.seed)
    rng = np.random.default_rng(args.seed)

    def oracle(obs, info):
        # No optimal action where an episode has just ended: its next action is ignored.
        return np.array([rng.choice(np.flatnonzero(o)) if o.any() else 0 for o in info["optimal_actions"]])

    def random_walk(obs, info):
        return rng.integers(0, 7 if args.stop == "on" else 6, envs.num_envs)

    scores = {name: score(envs, agent, args.episodes) for name, agent in [("oracle", oracle), ("random", random_walk)]}
    for name, (sr, spl) in scores.items():
        print(f"{name:>7}: SR {100 * sr:5.1f}%  SPL {100 * spl:5.1f}%  ({args.episodes} episodes, {args.suite}, "
              f"stop {args.stop})")
    envs.close()
    if args.check:
        assert scores["oracle"][0] == 1.0, scores
        assert scores["random"][0] < 1.0, scores


if __name__ == "__main__":
    main()
