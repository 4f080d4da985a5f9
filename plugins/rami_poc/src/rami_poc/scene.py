"""A logical view of what the PoC vehicle knows, as a scene: a top view (x east, y north) and a status panel.

The world is a state machine of knowledge, not a simulator with a track, so the view shows what the
operations acquired: the vehicle, the received waypoint, the buoys and gate found, the interesting points,
the pipeline structures (the damaged pipe in red) and the main pipe, plus the sensors and physical changes.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from mmframework.scene import Line, Marker, Polygon, Scene, Shape, Text

if TYPE_CHECKING:
    from .world import Vector, World

_COLOURS = {"yellow": "#ffd400", "red": "#d62728", "green": "#2ca02c", "blue": "#1f77b4", "black": "#111111"}


def _xy(position: Vector) -> tuple[float, float]:
    # NED (north, east, down) to the scene's (x east, y north).
    return (position[1], position[0])


def rami_scene(world: World) -> Scene:
    """The vehicle's knowledge now."""
    shapes: list[Shape] = []
    for waypoint in world.waypoints:
        shapes.append(Marker(at=_xy(waypoint), fill="#2ca02c", colour="#2ca02c", size=9, legend="waypoint"))
    if world.path:
        shapes.append(
            Line(points=[_xy(world.position), *map(_xy, world.path)], colour="#e377c2", dashed=True, legend="path")
        )
    if world.gate is not None:
        shapes.append(Line(points=[_xy(world.gate.left), _xy(world.gate.right)], colour="#ffd400", legend="gate"))
    for point in world.interesting_points:
        shapes.append(
            Marker(at=_xy(point), symbol="diamond", fill="#ff7f0e", colour="#ff7f0e", size=5, legend="to verify")
        )
    for buoy in world.buoys:
        shapes.append(
            Marker(
                at=_xy(buoy.position),
                fill=_COLOURS.get(buoy.colour, buoy.colour),
                colour="#39ff14",
                width=2,
                size=7,
                layer=1,
                legend="buoy found",
                label=f"{buoy.colour} buoy",
            )
        )
    for pipeline in world.pipelines:
        x, y = _xy(pipeline.position)
        damaged = pipeline.damaged_pipe is not None
        target = pipeline is world.target_pipeline
        shapes.append(
            Polygon(
                points=[(x - 1.5, y - 1), (x + 1.5, y - 1), (x + 1.5, y + 1), (x - 1.5, y + 1)],
                colour="#d62728" if damaged else "#dddddd",
                width=2.5 if target else 1,
                fill="#5a2a2a" if damaged else "#3a4a5a",
                legend="pipeline structure",
                label=f"pipeline {pipeline.console_marker}"
                + (f", damaged {pipeline.damaged_pipe.side} pipe" if pipeline.damaged_pipe is not None else "")
                + (" (target)" if target else ""),
            )
        )
    if world.main_pipe is not None:
        shapes.append(
            Marker(
                at=_xy(world.main_pipe.end),
                symbol="square",
                fill="#ffd400",
                colour="#ffd400",
                size=6,
                legend="main pipe end",
                label=f"main pipe ({len(world.main_pipe.markers)} markers read)",
            )
        )
    shapes.append(
        Marker(
            at=_xy(world.position),
            symbol="arrow",
            heading=90.0,
            fill="#ffd400",
            colour="black",
            size=10,
            layer=3,
            legend="vehicle",
            label=f"vehicle, depth {world.position[2]:.1f} m",
        )
    )
    x0, y0, x1, y1 = Scene(shapes=shapes).extent()
    side = max(x1 - x0, y1 - y0, 20.0)
    x1, y1 = x0 + side, y0 + side
    on = [name for name in ("camera", "sonar", "receiver") if getattr(world.sensors, name)]
    status = [
        f"sensors on: {', '.join(on) or 'none'}",
        f"valve {'closed' if world.valve_closed else 'open'}; ring {world.ring}"
        + (" (on board)" if world.ring_on_board else ""),
    ]
    # The status panel sits in a band below the top view, in scene units.
    band = side * 0.12
    for i, line in enumerate(status):
        shapes.append(Text(at=(x0 + side * 0.02, y0 - band * (0.35 + 0.45 * i)), label=line, colour="#dddddd"))
    return Scene(
        title="RAMI PoC: what the vehicle knows",
        bounds=(x0, y0 - band, x1, y1),
        x_label="east (m)",
        y_label="north (m)",
        shapes=shapes,
    )
