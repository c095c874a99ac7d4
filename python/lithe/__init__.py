"""lithe: BEHAVIOR-100 household activities as Gymnasium environments, vectorised in C++,
with lithe's text encoders and studies (docs/python.md).

    import lithe
    env = lithe.make("locking_every_window", simulator="symbolic", encoder="hashing")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

The plugins are those of the ``lithe`` command (its registry and search path: the installed
plugin folder, ``plugin_path=``, then $LITHE_PLUGIN_PATH); gymnasium is optional (when it is
importable, environments are gymnasium.Env and ``gymnasium.make("lithe/<activity>-v0")``
works).
"""

from . import _lithe
from ._env import Env, make
from ._lithe import (BddlError, Error, InvalidArgument, LoadError, PluginError, SpecError,
                     StateError, UnknownPlugin, Unsupported, WriteError)
from ._study import load_results, run
from ._vector import VectorEnv

__version__ = _lithe.__version__
#: The SDK's plugin ABI version the module was built with.
ABI_VERSION = _lithe.abi_version
#: The seven primitives, in action order (action[0]).
PRIMITIVES = ("GRASP", "TOGGLE_ON", "TOGGLE_OFF", "OPEN", "CLOSE", "PLACE_INSIDE",
              "PLACE_ON_TOP")

__all__ = ["Env", "VectorEnv", "Encoder", "make", "encoder", "run", "load_results",
           "activities", "plugins", "plugin_params", "Error", "InvalidArgument", "BddlError",
           "SpecError", "PluginError", "LoadError", "UnknownPlugin", "StateError",
           "Unsupported", "WriteError", "PRIMITIVES", "ABI_VERSION", "__version__"]


def _paths(plugin_path):
    return [plugin_path] if isinstance(plugin_path, str) else list(plugin_path or [])


class Encoder:
    """A lithe encoder plugin (made by :func:`lithe.encoder`), cached as the CLI's are (the
    ``cache_size`` parameter every encoder has)."""

    def __init__(self, name, plugin_path=None, **params):
        self.name, self.params = name, dict(params)
        self._core = _lithe.EncoderCore(name, self.params, _paths(plugin_path))

    @property
    def dim(self):
        """The vector dimension."""
        return self._core.dim

    def encode(self, texts):
        """The float32 vectors of ``texts`` (a list: shape (n, dim)), or of one str (shape
        (dim,)); a batch gives exactly the rows single calls give."""
        if isinstance(texts, str):
            return self._core.encode([texts])[0]
        return self._core.encode(list(texts))

    def similarity(self, texts):
        """The cosine similarity matrix of ``texts`` (n x n float64), as the studies compute
        it (an encoder that fits a corpus is fitted on these texts)."""
        import numpy as np
        return np.array(self._core.similarity(list(texts)), dtype=np.float64)

    def cache_stats(self):
        """The host cache's hits, misses, size and capacity."""
        return self._core.cache_stats()

    def __repr__(self):
        return f"lithe.Encoder({self.name!r}, dim={self.dim})"


def encoder(name, plugin_path=None, **params):
    """Makes the encoder plugin ``name`` ("hashing", "wordnet", "bert", or a third party's)
    with its parameters (``lithe.plugin_params("encoder", name)``), checked as the CLI checks
    ``--param``."""
    return Encoder(name, plugin_path, **params)


def activities(plugin_path=None):
    """Every activity name the activity plugins serve, sorted."""
    return _lithe.activity_names(_paths(plugin_path))


def plugins(kind, plugin_path=None):
    """The plugin names of a kind: "simulator", "activity", "encoder" or "learner"."""
    return _lithe.plugin_names(kind, _paths(plugin_path))


def plugin_params(kind, name, plugin_path=None):
    """A plugin's parameters: dicts of name, type, default, doc and choices."""
    return _lithe.plugin_params(kind, name, _paths(plugin_path))


def _register_gymnasium():
    """gymnasium.make("lithe/<activity>-v0", **make's arguments) for every activity."""
    try:
        import gymnasium
    except ImportError:
        return
    for name in activities():
        env_id = f"lithe/{name}-v0"
        if env_id not in gymnasium.registry:
            gymnasium.register(env_id, entry_point="lithe:Env", kwargs={"activity": name},
                               disable_env_checker=False)


_register_gymnasium()
