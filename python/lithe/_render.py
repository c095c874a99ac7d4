"""Env.render: the state text ("ansi")."""

from . import _lithe

RENDER_MODES = ("ansi",)
#: Modes that need the simulator's scene geometry at reset.
SCENE_MODES = ()


def render(env, mode):
    if mode == "ansi":
        return env._core.texts()["state"]
    raise ValueError(f"render_mode {mode!r}: expected one of {RENDER_MODES}")
