"""lithe.Env: one lithe activity in one simulator, with Gymnasium's API."""

from . import _lithe, _render, _spaces

_Base = _spaces._gym.Env if _spaces._gym is not None else object

ACTION_FORMATS = ("multidiscrete", "flat")


def env_config(activity, simulator, encoder, bddl, plugin_path, observation, parts, params):
    """The keyword dict lithe._lithe's environments are made from."""
    encoder_name, encoder_params = None, {}
    if encoder is not None:
        if isinstance(encoder, str):
            encoder_name = encoder
        elif hasattr(encoder, "name") and hasattr(encoder, "params"):  # a lithe.Encoder
            encoder_name, encoder_params = encoder.name, dict(encoder.params)
        else:
            encoder_name, encoder_params = encoder[0], dict(encoder[1])
    if parts is None:  # what the observation needs, and the mask for info
        parts = ("text", "mask") if encoder_name else ("text", "facts", "mask")
    return {"activity": activity, "simulator": simulator, "simulator_params": dict(params),
            "encoder": encoder_name, "encoder_params": encoder_params,
            "bddl": [bddl] if isinstance(bddl, str) else list(bddl or []),
            "plugin_path": [plugin_path] if isinstance(plugin_path, str) else list(plugin_path or []),
            "parts": list(parts), "observation": observation}


def check_action_format(action_format):
    if action_format not in ACTION_FORMATS:
        raise ValueError(f"action_format {action_format!r}: expected one of {ACTION_FORMATS}")
    return action_format == "flat"


class Env(_Base):
    """A lithe activity in a lithe simulator, as a Gymnasium environment.

    Made by :func:`lithe.make`, which documents the parameters. ``reset(seed=s)`` starts the
    episode sequence splitmix64(s + k), k = 0, 1, ... (the `random` and `ppo` learners' episode
    seeds), so ``reset(seed=s)`` followed by plain ``reset()`` calls gives the episodes of
    ``lithe run`` with learner seed s. Episodes end by termination (the goal holds) or
    truncation (the simulator's ``max_steps``); ``step`` after either raises
    :class:`lithe.StateError` until ``reset``.
    """

    metadata = {"render_modes": list(_render.RENDER_MODES), "render_fps": 4}

    def __init__(self, activity, simulator="simbody", encoder=None, seed=None, bddl=None,
                 plugin_path=None, *, action_format="multidiscrete", observation="concat",
                 parts=None, render_mode=None, **params):
        self._flat = check_action_format(action_format)
        if render_mode is not None and render_mode not in _render.RENDER_MODES:
            raise ValueError(f"render_mode {render_mode!r}: expected one of {_render.RENDER_MODES}")
        self.render_mode = render_mode
        self._config = env_config(activity, simulator, encoder, bddl, plugin_path, observation,
                                  parts, params)
        self._core = _lithe.EnvCore(self._config)
        self.spec_info = self._core.spaces()
        n_objects = self.spec_info["n_objects"]
        self.action_space = _spaces.action_space(self.spec_info["n_primitives"], n_objects,
                                                 self._flat)
        self.observation_space = _spaces.observation_space(self.spec_info["obs_dim"], n_objects)
        self._default_seed = seed
        self._reset_once = False
        self._geometry = render_mode in _render.SCENE_MODES

    @property
    def object_names(self):
        """The action objects, in action order."""
        return list(self.spec_info["object_names"])

    @property
    def primitive_names(self):
        """The seven primitives, in action order."""
        return list(self.spec_info["primitive_names"])

    def reset(self, *, seed=None, options=None):
        """Starts an episode: returns (observation, info). ``options`` are the simulator's reset
        options (e.g. ``{"geometry": True}`` for simbody's scene geometry in info["metrics"])."""
        if seed is None and not self._reset_once:
            seed = self._default_seed
        if _Base is not object:
            super().reset(seed=seed)
        self._reset_once = True
        options = dict(options or {})
        if self._geometry:
            options.setdefault("geometry", True)
        return self._core.reset(seed, options)

    def step(self, action):
        """Applies one action: returns (observation, reward, terminated, truncated, info).
        An action outside the action space raises ValueError naming the space."""
        return self._core.step(action, self._flat)

    def render(self):
        """The current scene: the state text ("ansi"), an SVG document ("svg") or an RGB array
        of shape (height, width, 3) ("rgb_array"), as chosen by ``render_mode``; None without
        a render mode."""
        if self.render_mode is None:
            return None
        return _render.render(self, self.render_mode)

    def close(self):
        """Releases the simulator (further calls raise)."""
        self._core = _Closed()

    def __repr__(self):
        return (f"lithe.Env({self.spec_info['activity']!r}, simulator="
                f"{self._config['simulator']!r}, encoder={self._config['encoder']!r})")


class _Closed:
    def __getattr__(self, name):
        raise _lithe.StateError("the environment is closed")


def make(activity, simulator="simbody", encoder=None, seed=None, bddl=None, plugin_path=None,
         **kwargs):
    """Makes a lithe environment with Gymnasium's API.

    Args:
        activity: an activity name (``lithe.activities()`` lists them), e.g. "storing_food".
        simulator: a simulator plugin, "simbody" (physics, the default) or "symbolic" (logic).
        encoder: None (observations are the state text, the goal text and the facts, as a dict),
            an encoder plugin name ("hashing", "wordnet", "bert"), a ``lithe.encoder(...)``, or
            a (name, params) pair: observations are then the float32 vector of the state text
            and of the goal text, concatenated (2 x dim; ``observation="sum"`` adds them: dim),
            as lithe's ``ppo`` sees them.
        seed: the seed of the first ``reset()`` called without one (None: from the OS).
        bddl: a folder (or list of folders) of <activity>/problem0.bddl read before the activity
            plugins, as the CLI's ``--bddl``.
        plugin_path: further plugin folders (third-party plugins), as ``--plugin-path``.
        action_format: "multidiscrete" (MultiDiscrete([7, objects]), the paper's pair) or
            "flat" (Discrete(7 * objects): action a is primitive a // objects on object
            a % objects, as BehaviorMPEnv decodes it).
        observation: "concat" or "sum" (with an encoder).
        parts: the observation parts the simulator computes, of ("text", "facts", "mask");
            default: what the observation needs, and the mask.
        render_mode: None, "ansi", "svg" or "rgb_array".
        **params: the simulator's parameters (``lithe.plugin_params("simulator", name)``), e.g.
            ``max_steps=32``; checked with the CLI's messages.

    Returns:
        lithe.Env (a gymnasium.Env when gymnasium is importable).
    """
    return Env(activity, simulator, encoder, seed, bddl, plugin_path, **kwargs)
