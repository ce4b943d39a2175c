"""mjnav: headless target-driven visual navigation benchmark (docs/PYTHON.md).

The C++ libraries behind the `mjnav` command, for Python:

    import mjnav
    data = mjnav.Dataset("data/house_0000.h5")   # views as read-only NumPy arrays
    split = mjnav.Split("split.json")
    print(data.depth.shape, data.next[0], split.train)
    mjnav.bench({"mine": my_policy}, data="data", split="split.json", out="results/mine")

Errors raise mjnav.Error (a RuntimeError) with the one-line message the CLI prints.
"""

from ._mjnav import Dataset, Error, Split, TargetView, __version__, bench

__all__ = ["Dataset", "Error", "Split", "TargetView", "__version__", "bench"]
