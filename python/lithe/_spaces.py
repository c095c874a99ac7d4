"""The spaces of lithe's environments: Gymnasium's when gymnasium is importable, else small
stand-ins with the same attributes (shape, dtype, n, nvec, spaces, contains, sample), so the
package needs nothing Debian lacks."""

import string

import numpy as np

try:
    import gymnasium as _gym
    from gymnasium import spaces as _gym_spaces
except ImportError:  # the module works without gymnasium
    _gym = None
    _gym_spaces = None

#: Characters a lithe state or goal text may hold (printable ASCII).
TEXT_CHARSET = string.printable
#: Longest state or goal text the Text spaces admit.
TEXT_MAX_LENGTH = 1 << 20
#: Number of predicates a fact may name (lithe.PREDICATES).
N_PREDICATES = 24


class _Space:
    def __init__(self, shape, dtype, seed=None):
        self.shape = shape
        self.dtype = None if dtype is None else np.dtype(dtype)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def __contains__(self, x):
        return self.contains(x)


class Discrete(_Space):
    def __init__(self, n, seed=None):
        super().__init__((), np.int64, seed)
        self.n = int(n)

    def contains(self, x):
        return isinstance(x, (int, np.integer)) and 0 <= int(x) < self.n

    def sample(self):
        return np.int64(self._rng.integers(self.n))

    def __repr__(self):
        return f"Discrete({self.n})"


class MultiDiscrete(_Space):
    def __init__(self, nvec, dtype=np.int64, seed=None):
        self.nvec = np.asarray(nvec, dtype=dtype)
        super().__init__(self.nvec.shape, dtype, seed)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and x.dtype.kind in "iu"
                and bool(np.all(x >= 0)) and bool(np.all(x < self.nvec)))

    def sample(self):
        return (self._rng.random(self.shape) * self.nvec).astype(self.dtype)

    def __repr__(self):
        return f"MultiDiscrete({self.nvec})"


class Box(_Space):
    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        super().__init__(tuple(shape), dtype, seed)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and bool(np.all(x >= self.low))
                and bool(np.all(x <= self.high)))

    def sample(self):
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(low, high).astype(self.dtype)

    def __repr__(self):
        return f"Box({self.shape}, {self.dtype})"


class Text(_Space):
    def __init__(self, max_length, min_length=0, charset=TEXT_CHARSET, seed=None):
        super().__init__(None, None, seed)
        self.max_length, self.min_length = max_length, min_length
        self.character_set = frozenset(charset)
        self._chars = sorted(self.character_set)

    def contains(self, x):
        return (isinstance(x, str) and self.min_length <= len(x) <= self.max_length
                and all(c in self.character_set for c in x))

    def sample(self):
        k = int(self._rng.integers(self.min_length, min(self.max_length, 64) + 1))
        return "".join(self._rng.choice(self._chars, size=k))


class Sequence(_Space):
    def __init__(self, space, seed=None, stack=False):
        super().__init__(None, None, seed)
        self.feature_space = space

    def contains(self, x):
        return all(self.feature_space.contains(item) for item in x)

    def sample(self):
        return tuple(self.feature_space.sample() for _ in range(int(self._rng.integers(5))))


class Dict(_Space):
    def __init__(self, spaces, seed=None):
        super().__init__(None, None, seed)
        self.spaces = dict(spaces)

    def __getitem__(self, key):
        return self.spaces[key]

    def contains(self, x):
        return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                and all(s.contains(x[k]) for k, s in self.spaces.items()))

    def sample(self):
        return {k: s.sample() for k, s in self.spaces.items()}


def _make(name, *args, **kwargs):
    cls = getattr(_gym_spaces, name) if _gym_spaces is not None else globals()[name]
    return cls(*args, **kwargs)


def action_space(n_primitives, n_objects, flat):
    """MultiDiscrete([7, objects]) (the paper's pair), or Discrete(7 * objects) when flat."""
    if flat:
        return _make("Discrete", n_primitives * n_objects)
    return _make("MultiDiscrete", [n_primitives, n_objects])


def observation_space(dim, n_objects):
    """A float32 Box of the encoder's vector (dim > 0), else a Dict of the state and goal texts
    and the facts, each an int32 row (predicate, a, b) with b = -1 for unary predicates."""
    if dim > 0:  # any finite float32: encoders declare no bounds, and their vectors are finite
        big = np.finfo(np.float32).max
        return _make("Box", -big, big, shape=(dim,), dtype=np.float32)
    fact = _make("Box", low=np.array([0, 0, -1], dtype=np.int32),
                 high=np.array([N_PREDICATES - 1, n_objects - 1, n_objects - 1], dtype=np.int32),
                 shape=(3,), dtype=np.int32)
    text = dict(max_length=TEXT_MAX_LENGTH, min_length=0, charset=TEXT_CHARSET)
    return _make("Dict", {"state": _make("Text", **text), "goal": _make("Text", **text),
                          "facts": _make("Sequence", fact, stack=True)})
