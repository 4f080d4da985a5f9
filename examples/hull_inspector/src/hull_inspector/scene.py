"""The hull seen from the side, as a scene for the web console (``mmf serve``) and ``mmf run --plot``.

x runs from the bow (0) to the stern in metres, y is height above the keel (the waterline at 10 m).
"""

from __future__ import annotations

from mmframework.scene import Line, Marker, Polygon, Scene, Shape, Text

from .world import HullWorld

_WATERLINE = 10.0


def hull_scene(world: HullWorld) -> Scene:
    """The hull, the anomalies found (inspected ones outlined), the dock and the vehicle."""
    length = world.scenario.hull_length
    shapes: list[Shape] = [
        Polygon(
            points=[(0, _WATERLINE), (length, _WATERLINE), (length * 0.95, 2), (length * 0.1, 0), (0, 4)],
            colour="#bbbbbb",
            fill="#444c55",
            legend="hull",
        ),
        Line(points=[(-5, _WATERLINE), (length + 5, _WATERLINE)], colour="#8fb3d0", dashed=True, legend="waterline"),
        Polygon(points=[(-5, 9), (-1, 9), (-1, 12), (-5, 12)], colour="#2ca02c", fill="#1f4f1f", legend="dock"),
    ]
    for index, anomaly in enumerate(world.found):
        inspected = index < world.inspected
        shapes.append(
            Marker(
                at=(anomaly.at, 5.0),
                fill="#d62728",
                colour="#39ff14" if inspected else "#d62728",
                width=2.5 if inspected else 1,
                layer=1,
                legend="anomaly inspected" if inspected else "anomaly found",
                label=f"{anomaly.kind}, {anomaly.size_cm:g} cm",
            )
        )
    # The vehicle sits at the dock or below the waterline at its depth, beside the last anomaly inspected.
    x = -3.0 if world.docked else (world.found[world.inspected - 1].at if world.inspected else 0.0)
    shapes.append(
        Marker(
            at=(x, _WATERLINE - world.depth if not world.docked else 10.5),
            symbol="arrow",
            heading=0.0,
            fill="#ffd400",
            colour="black",
            size=10,
            layer=2,
            legend="vehicle",
            label=f"vehicle, battery {world.battery:.0f}%",
        )
    )
    shapes.append(Text(at=(0, -3), label=f"{len(world.photos)} photos taken", colour="#dddddd"))
    return Scene(title="hull inspection", bounds=(-8, -6, length + 8, 16), x_label="from bow (m)", shapes=shapes)
