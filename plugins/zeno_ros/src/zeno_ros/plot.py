"""The mission map, like the thesis's RViz figures: safe area, buoys, gate, goals, surveys and the track.

matplotlib is imported here, with the headless ``Agg`` backend, only when a plot is asked for.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .world import ZenoWorld

# Buoy colours as drawn; an unknown colour name is passed to matplotlib as it is.
_DRAWN_COLORS = {"white": "#f4f4f4", "yellow": "#ffd400", "black": "#111111", "red": "#d62728"}


def plot_mission(world: ZenoWorld, path: Path, *, title: str | None = None) -> Path:
    """Draw the world and what the missions did to a PNG at ``path``; east is right, north is up.

    Args:
        world: the world after (or during) the missions.
        path: the image file to write.
        title: figure title; default the missions run.

    Returns:
        ``path``.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Polygon

    scenario = world.scenario
    fig, ax = plt.subplots(figsize=(7.5, 7.5))
    try:
        ax.set_facecolor("#1d3b53")  # water
        safe = [(v.east, v.north) for v in scenario.safe_area.vertices]
        ax.add_patch(Polygon(safe, closed=True, fill=False, edgecolor="red", linewidth=2, label="safe area"))
        area = scenario.buoy_area_center
        ax.add_patch(
            Circle(
                (area.east, area.north),
                scenario.buoy_area_radius,
                fill=False,
                edgecolor="#8fb3d0",
                linestyle=":",
                label="buoy area",
            )
        )
        labelled: set[str] = set()
        for mark in world.marks:
            _draw_mark(ax, mark, labelled, Circle)
        gate = scenario.gate
        ax.plot(
            [gate[0].position.east, gate[1].position.east],
            [gate[0].position.north, gate[1].position.north],
            color="#ffd400",
            linestyle="--",
            linewidth=1,
            label="gate",
        )
        for buoy in scenario.all_buoys:
            seen = world.objects.has(buoy.id)
            ax.scatter(
                buoy.position.east,
                buoy.position.north,
                s=90,
                color=_DRAWN_COLORS.get(buoy.color, buoy.color),
                edgecolors="lime" if seen else "grey",
                linewidths=2 if seen else 1,
                zorder=4,
            )
        track = world.sim.track
        if track:
            ax.plot(
                [p.east for p in track],
                [p.north for p in track],
                color="#ffd400",
                linewidth=1.2,
                label="Zeno track",
                zorder=3,
            )
        state = world.sim.state
        ax.scatter(
            state.east,
            state.north,
            marker=(3, 0, round(-_degrees(state.yaw))),
            s=160,
            color="#ffd400",
            edgecolors="black",
            zorder=5,
            label="Zeno",
        )
        ax.set_aspect("equal")
        _frame(ax, safe)
        ax.set_xlabel("east (m)")
        ax.set_ylabel("north (m)")
        tags = ", ".join(m.tag for m in world.history) or "no missions"
        ax.set_title(title or tags, fontsize=9, wrap=True)
        ax.legend(loc="upper left", fontsize=7, framealpha=0.8)
        ax.grid(color="#3d5b73", linewidth=0.5)
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=110, bbox_inches="tight")
    finally:
        plt.close(fig)
    return path


def _draw_mark(ax: Any, mark: Any, labelled: set[str], circle: Any) -> None:
    def label(name: str) -> str | None:
        if name in labelled:
            return None
        labelled.add(name)
        return name

    if mark.kind == "goal":
        goal = mark.points[-1]
        ax.scatter(goal.east, goal.north, s=140, color="#2ca02c", alpha=0.8, zorder=2, label=label("goal"))
    elif mark.kind == "survey" and mark.center is not None and mark.radius is not None:
        ax.add_patch(
            circle(
                (mark.center.east, mark.center.north),
                mark.radius,
                fill=False,
                edgecolor="#2ca02c",
                linewidth=1.5,
                label=label("survey area"),
            )
        )
    else:
        name = "gate crossing" if mark.kind == "gate" else "points around buoy"
        ax.plot(
            [p.east for p in mark.points],
            [p.north for p in mark.points],
            linestyle="none",
            marker="D",
            markersize=5,
            color="#e377c2" if mark.kind == "move" else "#ff7f0e",
            zorder=3,
            label=label(name),
        )


def _frame(ax: Any, safe: list[tuple[float, float]]) -> None:
    xs = [p[0] for p in safe]
    ys = [p[1] for p in safe]
    pad = 0.05 * max(max(xs) - min(xs), max(ys) - min(ys))
    ax.set_xlim(min(xs) - pad, max(xs) + pad)
    ax.set_ylim(min(ys) - pad, max(ys) + pad)


def _degrees(yaw: float) -> float:
    import math

    return math.degrees(yaw)
