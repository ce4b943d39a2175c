"""mjnav.VectorEnv and mjnav.Env: a suite's navigation episodes as Gymnasium environments,
stepped in C++ for the whole batch (python/env_binding.cpp) on the transition table, goal
regions and distances `mjnav bench` scores with. docs/PYTHON.md describes the contract."""
import numpy as np

from . import _mjnav
from .spaces import GYMNASIUM, Box, Dict, Discrete, MultiDiscrete, batch

if GYMNASIUM:
    import gymnasium
    import gymnasium.vector
    _EnvBase, _VectorBase = gymnasium.Env, gymnasium.vector.VectorEnv
    _NEXT_STEP = getattr(getattr(gymnasium.vector, "AutoresetMode", None), "NEXT_STEP", "NextStep")
else:
    _EnvBase, _VectorBase = object, object
    _NEXT_STEP = "NextStep"

#: The actions by index, as every mjnav agent and the bench number them.
ACTIONS = ("move_forward", "move_back", "move_left", "move_right", "rotate_ccw", "rotate_cw", "stop")


def _core(data, split, num_envs, single, copy, suite, tasks, observations, views, stop, max_steps, success_distance,
          success_angle_deg, goal_heading, semantic_steps, tasks_per_group, novel_targets, seed, reward, shuffle,
          stochastic):
    if isinstance(stop, bool):
        stop = "on" if stop else "off"
    if reward is not None and not isinstance(reward, dict):
        raise _mjnav.Error(f"reward: expected a dict of terms (progress, step, collision, success), got {reward!r}")
    settings = dict(data=str(data), split=str(split), suite="cross-scene" if suite is None else suite, stop=stop,
                    tasks_file="" if tasks is None else str(tasks), scene_dir="", tasks_per_group=tasks_per_group,
                    novel_targets=novel_targets, max_steps=max_steps, success_distance=success_distance,
                    success_angle_deg=success_angle_deg, goal_heading=goal_heading, semantic_steps=semantic_steps,
                    threshold_steps=40, maps=0, seed=seed)
    if views is not None and (isinstance(views, bool) or not isinstance(views, int) or views < 1):
        raise _mjnav.Error(f"views: expected a positive number of views per observation, got {views!r}")
    return _mjnav._NavEnvCore(settings, suite is not None, num_envs, observations, views or 0, reward or {}, shuffle,
                              bool(stochastic), single, copy)


def _observation_space(core):
    """One environment's observation space, from the arrays the core returns."""
    spaces = {}
    for name, dtype, shape, part in core.columns():
        if part != "obs":
            continue
        if name == "prev_action":
            spaces[name] = Discrete(len(ACTIONS) + 1, start=-1)  # -1 at an episode's start
        elif name == "goal_label":
            spaces[name] = Discrete(len(core.goal_labels))
        elif dtype == "B":
            spaces[name] = Box(0, 255, tuple(shape), np.uint8)
        elif dtype == "f":
            spaces[name] = Box(0.0, np.inf, tuple(shape), np.float32)  # metres, 0 = no return
        else:
            spaces[name] = Box(-2, np.iinfo(np.int32).max, tuple(shape), np.int32)  # object id, -1 structure, -2 nothing
    return Dict(spaces)


class _Common:
    """What both environments share: the task list, the scenes, closing."""

    @property
    def num_tasks(self):
        return self._core.num_tasks

    @property
    def suite(self):
        return self._core.suite

    @property
    def scene_names(self):
        return list(self._core.scene_names)

    @property
    def goal_labels(self):
        """The semantic suite's goal categories, by goal_label."""
        return list(self._core.goal_labels)

    def task(self, index):
        """Task `index` (info["task"]): scene, start and target states (and names), group, goal_label."""
        return self._core.task(index)

    def close(self, **kwargs):
        """Frees the datasets; closing again does nothing."""
        core = getattr(self, "_core", None)  # None when __init__ failed (gymnasium's __del__ closes)
        if core is not None and not core.closed:
            core.close()
        self.closed = True

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class VectorEnv(_Common, _VectorBase):
    """`num_envs` episodes of a suite at once, Gymnasium's vector API with next-step autoreset:
    an environment that ends at one step (terminated or truncated, its final observation
    returned) ignores its action at the next step and begins its next task (reward 0).

    data, split: the dataset folder and split.json; suite: cross-scene (default), cross-target,
    reversed, semantic or trained, or tasks: a tasks.json (its suite). observations: depth, rgb,
    rgbd or semantic (or a list such as "rgb,depth,semantic"); views: K views per observation
    (default: the data's views per node). stop: True ("on"), success iff stop inside the goal
    region, or False, success on entering it. The other settings are `mjnav bench`'s flags with
    its ranges; reward: the shaped reward's terms {progress, step, collision, success}. shuffle:
    tasks in a seeded random order per pass (reset(seed=...) picks it); False: the suite's order.
    copy=False returns the same observation arrays every step, rewritten (no allocation).

    step() takes [num_envs] actions (a move that collides: the agent stays, the step counts, the
    collision penalty), or [num_envs, 7] float probabilities, to which it applies bench's rule
    (the paper's): the most probable action, or with stochastic=True one drawn without
    replacement from the episode's seeded stream, the next one when it collides."""

    metadata = {"autoreset_mode": _NEXT_STEP, "render_modes": []}
    render_mode = None

    def __init__(self, data, split, num_envs=8, *, suite=None, tasks=None, observations="depth", views=None,
                 stop=True, max_steps=100, success_distance=1.0, success_angle_deg=90.0, goal_heading="strict",
                 semantic_steps=5, tasks_per_group=1000, novel_targets=40, seed=0, reward=None, shuffle=True,
                 stochastic=False, copy=True):
        self.closed = False
        self._core = _core(data, split, num_envs, False, copy, suite, tasks, observations, views, stop, max_steps,
                           success_distance, success_angle_deg, goal_heading, semantic_steps, tasks_per_group,
                           novel_targets, seed, reward, shuffle, stochastic)
        self.num_envs = self._core.num_envs
        self.single_observation_space = _observation_space(self._core)
        self.single_action_space = Discrete(len(ACTIONS))
        self.observation_space = batch(self.single_observation_space, self.num_envs)
        self.action_space = MultiDiscrete(np.full(self.num_envs, len(ACTIONS)))

    def reset(self, *, seed=None, options=None):
        """(obs, info). With a seed, a new task order from it; without, the next tasks."""
        return self._core.reset(seed, options)

    def step(self, actions):
        """actions: [num_envs] integers in 0..6, or [num_envs, 7] probabilities (bench's rule)
        -> (obs, reward, terminated, truncated, info)."""
        return self._core.step(actions)

    def _time_cpp_steps(self, actions):
        """Seconds for the steps of `actions` [T, num_envs] in C++ alone: the same work as step(),
        into reused arrays, without Python (bench/python_env.py's baseline)."""
        return self._core.time_steps(np.ascontiguousarray(actions, dtype=np.int64))


class Env(_Common, _EnvBase):
    """One episode at a time (gymnasium.Env): reset() begins the next task, step(action) takes one
    action in 0..6 (or 7 float probabilities, bench's rule) and returns (obs, reward, terminated,
    truncated, info) with Python scalars; stepping an ended episode raises. The settings are
    VectorEnv's."""

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, data, split, *, suite=None, tasks=None, observations="depth", views=None, stop=True,
                 max_steps=100, success_distance=1.0, success_angle_deg=90.0, goal_heading="strict", semantic_steps=5,
                 tasks_per_group=1000, novel_targets=40, seed=0, reward=None, shuffle=True, stochastic=False):
        self.closed = False
        self._core = _core(data, split, 1, True, True, suite, tasks, observations, views, stop, max_steps,
                           success_distance, success_angle_deg, goal_heading, semantic_steps, tasks_per_group,
                           novel_targets, seed, reward, shuffle, stochastic)
        self.observation_space = _observation_space(self._core)
        self.action_space = Discrete(len(ACTIONS))

    def reset(self, *, seed=None, options=None):
        return self._core.reset(seed, options)

    def step(self, action):
        return self._core.step(action)


__all__ = ["ACTIONS", "Env", "VectorEnv"]
