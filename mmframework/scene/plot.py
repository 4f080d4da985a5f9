"""Draws a ``Scene`` to a PNG with matplotlib (``mmf run --plot``): the same shapes the web console draws.

matplotlib is imported here, with the headless ``Agg`` backend, only when a plot is asked for.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from . import Circle, Line, Marker, Polygon, Scene, Text

# matplotlib marker for each scene symbol; an arrow is a triangle turned to its heading.
_SYMBOLS = {"dot": "o", "diamond": "D", "square": "s"}


def draw_scene(scene: Scene, path: Path) -> Path:
    """Write ``scene`` as a PNG at ``path`` (x right, y up, equal axes) and return ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle as CirclePatch
    from matplotlib.patches import Polygon as PolygonPatch

    fig, ax = plt.subplots(figsize=(7.5, 7.5))
    try:
        ax.set_facecolor(scene.background)
        legends: set[str] = set()

        def legend(shape: Any) -> str | None:
            # One legend line per entry, however many shapes carry it.
            if shape.legend is None or shape.legend in legends:
                return None
            legends.add(shape.legend)
            return str(shape.legend)

        for shape in sorted(scene.shapes, key=lambda s: s.layer):
            style: dict[str, Any] = {"linestyle": "--" if shape.dashed else "-", "zorder": 2 + shape.layer}
            if isinstance(shape, Polygon):
                ax.add_patch(
                    PolygonPatch(
                        shape.points,
                        closed=True,
                        fill=shape.fill is not None,
                        facecolor=shape.fill or "none",
                        edgecolor=shape.colour,
                        linewidth=shape.width,
                        label=legend(shape),
                        **style,
                    )
                )
            elif isinstance(shape, Circle):
                ax.add_patch(
                    CirclePatch(
                        shape.center,
                        shape.radius,
                        fill=shape.fill is not None,
                        facecolor=shape.fill or "none",
                        edgecolor=shape.colour,
                        linewidth=shape.width,
                        label=legend(shape),
                        **style,
                    )
                )
            elif isinstance(shape, Line):
                ax.plot(
                    [p[0] for p in shape.points],
                    [p[1] for p in shape.points],
                    color=shape.colour,
                    linewidth=shape.width,
                    label=legend(shape),
                    **style,
                )
            elif isinstance(shape, Marker):
                symbol: Any = _SYMBOLS.get(shape.symbol)
                if symbol is None:  # an arrow: a triangle whose tip points along the heading
                    symbol = (3, 0, round((shape.heading or 90.0) - 90.0))
                ax.scatter(
                    shape.at[0],
                    shape.at[1],
                    marker=symbol,
                    s=(shape.size * 1.6) ** 2,
                    color=shape.fill,
                    edgecolors=shape.colour,
                    linewidths=shape.width,
                    zorder=2 + shape.layer,
                    label=legend(shape),
                )
            elif isinstance(shape, Text) and shape.label:
                ax.text(shape.at[0], shape.at[1], shape.label, color=shape.colour, fontsize=shape.size * 0.75)
            if isinstance(shape, Marker) and shape.label:
                ax.annotate(
                    shape.label,
                    shape.at,
                    textcoords="offset points",
                    xytext=(6, 6),
                    fontsize=7,
                    color="#dddddd",
                )
        x0, y0, x1, y1 = scene.extent()
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        ax.set_xlabel(scene.x_label)
        ax.set_ylabel(scene.y_label)
        ax.set_title(scene.title, fontsize=9, wrap=True)
        if legends:
            ax.legend(loc="best", fontsize=7, framealpha=0.8)
        if scene.grid is not None:
            ax.set_xticks(_ticks(x0, x1, scene.grid))
            ax.set_yticks(_ticks(y0, y1, scene.grid))
            ax.grid(color="#3d5b73", linewidth=0.5)
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=110, bbox_inches="tight")
    finally:
        plt.close(fig)
    return path


def _ticks(low: float, high: float, step: float) -> list[float]:
    first = math.ceil(low / step) * step
    count = int((high - first) / step) + 1
    return [first + i * step for i in range(max(count, 0))]
