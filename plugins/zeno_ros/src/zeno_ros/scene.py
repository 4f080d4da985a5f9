"""Zeno's mission map as a scene, like the thesis's RViz figures: safe area, buoys, gate, goals, surveys, track.

``mmf run --plot``, ``mmf send --plot`` and the web console (``mmf serve``) all draw this one scene.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from mmframework.scene import Circle, Line, Marker, Polygon, Scene, Shape

if TYPE_CHECKING:
    from .journal import Mark
    from .world import ZenoWorld

# Buoy colours as drawn; an unknown colour name is passed on as it is (a CSS colour name).
DRAWN_COLOURS = {"white": "#f4f4f4", "yellow": "#ffd400", "black": "#111111", "red": "#d62728"}
FOUND = "#39ff14"
NOT_FOUND = "#8a8a8a"
ZENO = "#ffd400"


def zeno_scene(world: ZenoWorld, *, title: str | None = None) -> Scene:
    """The world now, and what the missions did to it; x is east, y is north (metres).

    Args:
        world: the world during or after the missions.
        title: the scene's title; default the missions run.
    """
    scenario = world.scenario
    safe = [(v.east, v.north) for v in scenario.safe_area.vertices]
    area = scenario.buoy_area_center
    shapes: list[Shape] = [
        Polygon(points=safe, colour="red", width=2, legend="safe area", label="safe area"),
        Circle(
            center=(area.east, area.north),
            radius=scenario.buoy_area_radius,
            colour="#8fb3d0",
            dashed=True,
            legend="buoy area",
            label="buoy area",
        ),
    ]
    shapes += [shape for mark in world.marks for shape in _mark_shapes(mark)]
    gate = scenario.gate
    shapes.append(
        Line(
            points=[(gate[0].position.east, gate[0].position.north), (gate[1].position.east, gate[1].position.north)],
            colour=ZENO,
            dashed=True,
            legend="gate",
            label="gate",
        )
    )
    for buoy in scenario.all_buoys:
        found = world.objects.has(buoy.id)
        shapes.append(
            Marker(
                at=(buoy.position.east, buoy.position.north),
                fill=DRAWN_COLOURS.get(buoy.color, buoy.color),
                colour=FOUND if found else NOT_FOUND,
                width=2.5 if found else 1,
                size=7,
                layer=2,
                legend="buoy found" if found else "buoy not found yet",
                label=f"{buoy.color} buoy{' (found)' if found else ''}",
            )
        )
    track = world.sim.track
    if len(track) >= 2:
        shapes.append(
            Line(points=[(p.east, p.north) for p in track], colour=ZENO, width=1.2, layer=1, legend="Zeno track")
        )
    state = world.sim.state
    shapes.append(
        Marker(
            at=(state.east, state.north),
            symbol="arrow",
            # The simulator's yaw is clockwise from north; a scene heading is counter-clockwise from east.
            heading=90.0 - math.degrees(state.yaw),
            fill=ZENO,
            colour="black",
            size=10,
            layer=3,
            legend="Zeno",
            label="Zeno",
        )
    )
    xs = [p[0] for p in safe]
    ys = [p[1] for p in safe]
    pad = 0.05 * max(max(xs) - min(xs), max(ys) - min(ys))
    return Scene(
        title=title or (", ".join(m.tag for m in world.history) or "no missions"),
        bounds=(min(xs) - pad, min(ys) - pad, max(xs) + pad, max(ys) + pad),
        x_label="east (m)",
        y_label="north (m)",
        grid=_grid_step(max(max(xs) - min(xs), max(ys) - min(ys))),
        shapes=shapes,
    )


def _mark_shapes(mark: Mark) -> list[Shape]:
    if mark.kind == "goal":
        goal = mark.points[-1]
        return [
            Marker(at=(goal.east, goal.north), fill="#2ca02c", colour="#2ca02c", size=9, legend="goal", label="goal")
        ]
    if mark.kind == "survey" and mark.center is not None and mark.radius is not None:
        return [
            Circle(
                center=(mark.center.east, mark.center.north),
                radius=mark.radius,
                colour="#2ca02c",
                width=1.5,
                legend="survey area",
                label=f"survey ({mark.mission})",
            )
        ]
    name = "gate crossing" if mark.kind == "gate" else "points around buoy"
    colour = "#e377c2" if mark.kind == "move" else "#ff7f0e"
    return [
        Marker(at=(p.east, p.north), symbol="diamond", fill=colour, colour=colour, size=4, layer=1, legend=name)
        for p in mark.points
    ]


def _grid_step(span: float) -> float:
    # About ten grid lines across the safe area, at a round number of metres.
    raw = span / 10
    magnitude = 10 ** math.floor(math.log10(raw)) if raw > 0 else 1.0
    return next(m * magnitude for m in (1, 2, 5, 10) if m * magnitude >= raw)
