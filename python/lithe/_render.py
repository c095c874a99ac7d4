"""Env.render: the state text ("ansi"), or the scene as SVG text ("svg") or an RGB array
("rgb_array"). A simulator that reports scene geometry (simbody, reset option `geometry`) is
drawn as `lithe scene render` draws it; one that does not (symbolic) as its state text."""

import io
from xml.sax.saxutils import escape

import numpy as np

from . import _lithe

RENDER_MODES = ("ansi", "svg", "rgb_array")
#: Modes that ask the simulator for its scene geometry at reset.
SCENE_MODES = ("svg", "rgb_array")


def render(env, mode):
    if mode == "ansi":
        return env._core.texts()["state"]
    if mode not in SCENE_MODES:
        raise ValueError(f"render_mode {mode!r}: expected one of {RENDER_MODES}")
    svg = scene_svg(env)
    return svg if mode == "svg" else png_to_rgb(_lithe.svg_to_png(svg))


def scene_svg(env):
    title = f"{env.spec_info['activity']} ({env._config['simulator']})"
    svg = env._core.scene_svg(title)
    return svg or text_svg(title, env._core.texts()["state"])


def text_svg(title, state):
    """The state text as an SVG document, a sentence a line (no geometry to draw)."""
    lines = [title, ""] + [s.strip() + "." for s in state.split(".") if s.strip()]
    height = 20 * len(lines) + 20
    width = 10 + 7 * max(len(line) for line in lines)
    rows = "".join(f'<text x="10" y="{20 * (i + 1)}" font-family="monospace" font-size="12">'
                   f"{escape(line)}</text>" for i, line in enumerate(lines))
    return (f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}">'
            f'<rect width="100%" height="100%" fill="white"/>{rows}</svg>')


def png_to_rgb(data):
    """The RGB array (height, width, 3) of PNG bytes, by Pillow (python3-pil)."""
    try:
        from PIL import Image
    except ImportError as e:
        raise _lithe.Unsupported("render_mode 'rgb_array' decodes the scene's PNG with Pillow, "
                                 "which is not importable (apt-get install python3-pil); "
                                 "render_mode 'svg' needs nothing") from e
    with Image.open(io.BytesIO(data)) as image:
        white = Image.new("RGBA", image.size, (255, 255, 255, 255))
        return np.asarray(Image.alpha_composite(white, image.convert("RGBA")).convert("RGB"))
