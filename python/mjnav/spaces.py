"""Observation and action spaces with Gymnasium's contract (`shape`, `dtype`, `n`, `seed()`,
`sample()`, `contains()`, `in`). When gymnasium is importable these are gymnasium.spaces
themselves; otherwise the small classes below, which follow gymnasium's documented behaviour for
the spaces mjnav uses: Box, Discrete (with `start`), MultiDiscrete and Dict."""
import numpy as np

try:  # the real thing where it is installed (it is not a Debian package)
    from gymnasium.spaces import Box, Dict, Discrete, MultiDiscrete, Space
    GYMNASIUM = True
except ImportError:
    GYMNASIUM = False

if not GYMNASIUM:

    class Space:
        """A set of values: `shape`, `dtype`, `sample()`, `contains(x)`, `seed(seed)`."""

        def __init__(self, shape=None, dtype=None, seed=None):
            self._shape = None if shape is None else tuple(shape)
            self.dtype = None if dtype is None else np.dtype(dtype)
            self.np_random = np.random.default_rng(seed)

        @property
        def shape(self):
            return self._shape

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)
            return [seed]

        def __contains__(self, x):
            return self.contains(x)

    class Box(Space):
        """Arrays of `shape` and `dtype` with every element in [low, high]."""

        def __init__(self, low, high, shape, dtype=np.float32, seed=None):
            super().__init__(shape, dtype, seed)
            self.low = np.full(self.shape, low, dtype=np.float64)
            self.high = np.full(self.shape, high, dtype=np.float64)

        def contains(self, x):
            if not isinstance(x, np.ndarray):
                try:
                    x = np.asarray(x, dtype=self.dtype)
                except (ValueError, TypeError):
                    return False
            return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape and
                        np.all(x >= self.low) and np.all(x <= self.high))

        def sample(self):
            if np.issubdtype(self.dtype, np.integer):
                info = np.iinfo(self.dtype)
                low = np.maximum(self.low, info.min)
                high = np.minimum(self.high, info.max)
                return self.np_random.integers(low, high, endpoint=True, dtype=np.int64).astype(self.dtype)
            # Bounded below only: low plus an exponential draw, as gymnasium samples such a box.
            bounded = np.isfinite(self.high)
            x = self.low + self.np_random.exponential(size=self.shape)
            width = np.where(bounded, self.high - self.low, 0.0)
            x = np.where(bounded, self.low + self.np_random.uniform(size=self.shape) * width, x)
            return x.astype(self.dtype)

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

        def __eq__(self, other):
            return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype and
                    np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

    class Discrete(Space):
        """The integers start, start + 1, ..., start + n - 1."""

        def __init__(self, n, seed=None, start=0):
            super().__init__((), np.int64, seed)
            self.n = np.int64(n)
            self.start = np.int64(start)

        def contains(self, x):
            if isinstance(x, (int, np.integer)) and not isinstance(x, (bool, np.bool_)):
                v = int(x)
            elif isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
                v = int(x)
            else:
                return False
            return int(self.start) <= v < int(self.start + self.n)

        def sample(self):
            return np.int64(self.start + self.np_random.integers(self.n))

        def __repr__(self):
            return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"

        def __eq__(self, other):
            return isinstance(other, Discrete) and self.n == other.n and self.start == other.start

    class MultiDiscrete(Space):
        """Integer arrays with element i in start[i] .. start[i] + nvec[i] - 1."""

        def __init__(self, nvec, dtype=np.int64, seed=None, start=None):
            self.nvec = np.array(nvec, dtype=dtype, copy=True)
            self.start = np.zeros_like(self.nvec) if start is None else np.array(start, dtype=dtype, copy=True)
            super().__init__(self.nvec.shape, dtype, seed)

        def contains(self, x):
            if isinstance(x, (list, tuple)):
                x = np.array(x)
            if not isinstance(x, np.ndarray) or x.shape != self.shape or not np.issubdtype(x.dtype, np.integer):
                return False
            return bool(np.all(x >= self.start) and np.all(x < self.start + self.nvec))

        def sample(self):
            return (self.start + self.np_random.integers(self.nvec)).astype(self.dtype)

        def __repr__(self):
            return f"MultiDiscrete({self.nvec}, start={self.start})"

        def __eq__(self, other):
            return (isinstance(other, MultiDiscrete) and np.array_equal(self.nvec, other.nvec) and
                    np.array_equal(self.start, other.start))

    class Dict(Space):
        """A dict of spaces; a value is a dict with the same keys, each in its space."""

        def __init__(self, spaces, seed=None):
            super().__init__(None, None, seed)
            self.spaces = dict(spaces)
            self.seed(seed)

        def seed(self, seed=None):
            super().seed(seed)
            seeds = np.random.SeedSequence(seed).spawn(len(self.spaces))
            for space, s in zip(self.spaces.values(), seeds):
                space.seed(int(s.generate_state(1)[0]))
            return [seed]

        def contains(self, x):
            return (isinstance(x, dict) and set(x) == set(self.spaces) and
                    all(space.contains(x[key]) for key, space in self.spaces.items()))

        def sample(self):
            return {key: space.sample() for key, space in self.spaces.items()}

        def __getitem__(self, key):
            return self.spaces[key]

        def keys(self):
            return self.spaces.keys()

        def __repr__(self):
            return "Dict(" + ", ".join(f"{k!r}: {s}" for k, s in self.spaces.items()) + ")"

        def __eq__(self, other):
            return isinstance(other, Dict) and self.spaces == other.spaces


def batch(space, n):
    """`n` copies of `space` stacked as a vector environment's space (gymnasium.vector.utils.batch_space)."""
    if GYMNASIUM:
        from gymnasium.vector.utils import batch_space
        return batch_space(space, n)
    if isinstance(space, Dict):
        return Dict({key: batch(s, n) for key, s in space.spaces.items()})
    if isinstance(space, Discrete):
        return MultiDiscrete(np.full(n, space.n), start=np.full(n, space.start))
    if isinstance(space, Box):
        low = np.broadcast_to(space.low, (n,) + space.shape)
        return Box(low.min(), space.high.max(), (n,) + space.shape, space.dtype)
    raise TypeError(f"cannot batch {space!r}")


__all__ = ["Box", "Dict", "Discrete", "MultiDiscrete", "Space", "GYMNASIUM", "batch"]
