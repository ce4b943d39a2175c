"""mjnav: headless target-driven visual navigation benchmark (docs/PYTHON.md).

The C++ libraries behind the `mjnav` command, for Python:

    import mjnav
    data = mjnav.Dataset("data/house_0000.h5")   # views as read-only NumPy arrays
    split = mjnav.Split("split.json")
    print(data.depth.shape, data.next[0], split.train)
    mjnav.bench({"mine": my_policy}, data="data", split="split.json", out="results/mine")
    envs = mjnav.VectorEnv("data", "split.json", num_envs=64, observations="depth")
    obs, info = envs.reset(seed=0)
    obs, reward, terminated, truncated, info = envs.step(envs.action_space.sample())

Errors raise mjnav.Error (a RuntimeError) with the one-line message the CLI prints.
"""

from . import spaces
from ._mjnav import Dataset, Error, Split, TargetView, __version__, bench
from .env import ACTIONS, Env, VectorEnv

__all__ = ["ACTIONS", "Dataset", "Env", "Error", "Split", "TargetView", "VectorEnv", "__version__", "bench", "spaces"]
