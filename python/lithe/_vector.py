"""lithe.VectorEnv: n lithe environments stepped together in C++ threads."""

import os

from . import _env, _lithe, _spaces

if _spaces._gym is not None:
    import gymnasium.vector as _gym_vector
    _VBase = _gym_vector.VectorEnv
    # Gymnasium 1.x names the autoreset modes; 0.29 has only this one.
    _AUTORESET = getattr(getattr(_gym_vector, "AutoresetMode", None), "SAME_STEP", "same-step")
else:
    _VBase = object
    _AUTORESET = "same-step"


class VectorEnv(_VBase):
    """n lithe environments stepped in C++ threads with the GIL released: batched numpy arrays
    in and out, Gymnasium's vector API.

    Autoreset is Gymnasium 0.29's *same-step* mode (``metadata["autoreset_mode"]``): when an
    environment's episode ends, ``step`` returns that step's reward, terminated and truncated,
    the next episode's first observation and info, and the ended episode's last observation and
    info in ``info["final_observation"]`` and ``info["final_info"]`` (object arrays, masked by
    ``info["_final_observation"]``). Environment i reset with seed s + i (``reset(seed=s)``) or
    seeds[i] (a list) runs exactly the episodes a single ``lithe.make(...)`` does after
    ``reset(seed=s + i)``, whatever the thread count.

    Args:
        activity_or_list: one activity for every environment, or a list with one per
            environment (their action spaces must agree: the same number of objects).
        n: the number of environments (default: the list's length, else 1).
        threads: C++ threads stepping them (default: the CPU count, at most n).
        the others: as :func:`lithe.make`.
    """

    metadata = {"autoreset_mode": _AUTORESET}

    def __init__(self, activity_or_list, n=None, simulator="simbody", encoder=None, seed=None,
                 bddl=None, plugin_path=None, *, threads=None, action_format="multidiscrete",
                 observation="concat", parts=None, **params):
        activities = ([activity_or_list] if isinstance(activity_or_list, str)
                      else list(activity_or_list))
        n = len(activities) if n is None else int(n)
        if len(activities) == 1:
            activities = activities * n
        if n < 1 or len(activities) != n:
            raise ValueError(f"VectorEnv: {len(activities)} activities for n={n} environments")
        self._flat = _env.check_action_format(action_format)
        configs = [_env.env_config(a, simulator, encoder, bddl, plugin_path, observation, parts,
                                   params) for a in activities]
        threads = min(n, os.cpu_count() or 1) if threads is None else int(threads)
        if threads < 1:
            raise ValueError(f"VectorEnv: threads must be at least 1, got {threads}")
        self._core = _lithe.VectorCore(configs, threads)
        infos = [self._core.spaces(i) for i in range(n)]
        objects = {i["activity"]: i["n_objects"] for i in infos}
        if len(set(objects.values())) > 1:
            raise ValueError("VectorEnv: the activities' action spaces differ (objects: "
                             + ", ".join(f"{a} {k}" for a, k in objects.items()) + ")")
        self.spec_info = infos[0]
        single_action = _spaces.action_space(infos[0]["n_primitives"], infos[0]["n_objects"],
                                             self._flat)
        single_obs = _spaces.observation_space(infos[0]["obs_dim"], infos[0]["n_objects"])
        if _VBase is not object:
            super().__init__(n, single_obs, single_action)
        else:
            self.num_envs = n
            self.single_observation_space, self.single_action_space = single_obs, single_action
        self._default_seed = seed
        self._reset_once = False

    @property
    def threads(self):
        """The threads stepping the environments (the caller's included)."""
        return self._core.threads

    def reset(self, *, seed=None, options=None):
        """Resets every environment: returns (observations, infos), batched.
        seed: None, an int s (environment i gets s + i) or a list of n ints or Nones."""
        if seed is None and not self._reset_once:
            seed = self._default_seed
        self._reset_once = True
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, int):
            seeds = [seed + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
        return self._core.reset(seeds, dict(options or {}))

    def step(self, actions):
        """Steps every environment: actions of shape (n, 2) (or (n,) with
        action_format="flat"); returns (observations, rewards, terminated, truncated, infos)."""
        return self._core.step(actions, self._flat)

    def close(self, **kwargs):
        """Releases the environments."""
        self._core = None
        self.closed = True
