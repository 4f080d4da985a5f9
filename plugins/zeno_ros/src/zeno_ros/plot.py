"""The mission map as a PNG: Zeno's scene (``scene.zeno_scene``) drawn by the framework's scene renderer.

matplotlib is imported by ``mmframework.scene.plot`` only when a plot is asked for.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .world import ZenoWorld


def plot_mission(world: ZenoWorld, path: Path, *, title: str | None = None) -> Path:
    """Draw the world and what the missions did to a PNG at ``path``; east is right, north is up.

    Args:
        world: the world after (or during) the missions.
        path: the image file to write.
        title: figure title; default the missions run.

    Returns:
        ``path``.
    """
    from mmframework.scene.plot import draw_scene

    from .scene import zeno_scene

    return draw_scene(zeno_scene(world, title=title), path)
