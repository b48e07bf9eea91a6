"""The observation and action spaces of ExplorationEnv.

Gymnasium's own spaces when gymnasium can be imported; otherwise small stand-ins with the same names and the parts
of their interface an agent uses (shape, dtype, low, high, sample(), contains(), seed()). Debian does not ship
gymnasium, so nothing here requires it.
"""
import numpy as np

try:  # pragma: no cover - depends on what is installed
    from gymnasium import spaces as _gymnasium_spaces
except ImportError:  # pragma: no cover
    _gymnasium_spaces = None


class _Space:
    def __init__(self, shape=None, dtype=None, seed=None):
        self.shape = shape
        self.dtype = None if dtype is None else np.dtype(dtype)
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        self.np_random = np.random.default_rng(seed)
        return [seed]


class Box(_Space):
    """Arrays of a fixed shape whose elements lie in [low, high]."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        shape = tuple(shape) if shape is not None else np.shape(low)
        super().__init__(shape, dtype, seed)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), shape).copy()

    def sample(self):
        """A random element: uniform where both bounds are finite, else normal (shifted past a finite bound), as
        Gymnasium's Box samples."""
        if np.issubdtype(self.dtype, np.integer):
            return self.np_random.integers(self.low, self.high, endpoint=True, dtype=self.dtype)
        low, high = self.low.astype(np.float64), self.high.astype(np.float64)
        bounded, below, above = np.isfinite(low) & np.isfinite(high), np.isfinite(low), np.isfinite(high)
        sample = self.np_random.normal(size=self.shape)
        sample = np.where(below & ~above, low + np.abs(sample), sample)
        sample = np.where(above & ~below, high - np.abs(sample), sample)
        sample = np.where(
            bounded, self.np_random.uniform(np.where(bounded, low, 0), np.where(bounded, high, 1)), sample
        )
        return sample.astype(self.dtype)

    def contains(self, x):
        """Whether `x` has the shape and lies within the bounds."""
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Sequence(_Space):
    """A variable number of elements of one space; here the rows of a (K, ...) array."""

    def __init__(self, space, seed=None):
        super().__init__(None, None, seed)
        self.feature_space = space

    def sample(self):
        """A random number (0 to 4) of elements, stacked."""
        count = int(self.np_random.integers(0, 5))
        return (
            np.stack([self.feature_space.sample() for _ in range(count)])
            if count
            else np.empty((0,) + self.feature_space.shape, dtype=self.feature_space.dtype)
        )

    def contains(self, x):
        """Whether every element belongs to the feature space."""
        return all(self.feature_space.contains(row) for row in x)

    __contains__ = contains

    def __repr__(self):
        return f"Sequence({self.feature_space!r})"


class Dict(_Space):
    """Named sub-spaces."""

    def __init__(self, spaces, seed=None):
        super().__init__(None, None, seed)
        self.spaces = dict(spaces)

    def __getitem__(self, key):
        return self.spaces[key]

    def sample(self):
        """A random element of each sub-space, by name."""
        return {key: space.sample() for key, space in self.spaces.items()}

    def contains(self, x):
        """Whether `x` has the same names, each in its sub-space."""
        return (
            isinstance(x, dict)
            and x.keys() == self.spaces.keys()
            and all(self.spaces[key].contains(value) for key, value in x.items())
        )

    __contains__ = contains

    def __repr__(self):
        return "Dict(" + ", ".join(f"{key}: {space!r}" for key, space in self.spaces.items()) + ")"


def box(low, high, shape, dtype):
    """A Box: gymnasium's when it is there."""
    if _gymnasium_spaces is not None:  # pragma: no cover
        return _gymnasium_spaces.Box(low=low, high=high, shape=shape, dtype=dtype)
    return Box(low, high, shape, dtype)


def sequence(space):
    """A Sequence: gymnasium's (stacked, as the observations are) when it is there."""
    if _gymnasium_spaces is not None:  # pragma: no cover
        try:
            return _gymnasium_spaces.Sequence(space, stack=True)
        except TypeError:  # gymnasium before 0.28 has no stack
            return _gymnasium_spaces.Sequence(space)
    return Sequence(space)


def dict_space(spaces):
    """A Dict: gymnasium's when it is there."""
    if _gymnasium_spaces is not None:  # pragma: no cover
        return _gymnasium_spaces.Dict(spaces)
    return Dict(spaces)
