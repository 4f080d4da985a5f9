"""The zeno world served live (`mmf vehicle zeno_ros --ros`): logs and statuses to a sink, the map as shapes."""

from __future__ import annotations

from typing import TYPE_CHECKING

from mmframework.link.live import LiveObject, Shape, VehicleSink

from .sim.vehicle import VehicleState

if TYPE_CHECKING:
    from .world import ZenoWorld

_BUOY_RGBA = {
    "red": (0.9, 0.1, 0.1, 1.0),
    "black": (0.1, 0.1, 0.1, 1.0),
    "white": (1.0, 1.0, 1.0, 1.0),
    "yellow": (1.0, 0.83, 0.0, 1.0),
}


class SinkRecorder:
    """The world's ``Recorder`` that forwards to a live sink (the ROS vehicle side)."""

    def __init__(self, sink: VehicleSink) -> None:
        """Forward to ``sink``."""
        self.sink = sink

    def log(self, time: float, level: str, node: str, text: str) -> None:
        """A ``/rosout`` line."""
        self.sink.log(time, level, node, text)

    def odometry(self, time: float, state: VehicleState) -> None:
        """A vehicle state sample."""
        self.sink.odometry(time, state.north, state.east, state.yaw, state.speed, state.yaw_rate)

    def mission_status(
        self, time: float, tag: str, mission_id: int, status: str, reason: str, buoys_found: list[str]
    ) -> None:
        """A mission status change."""
        self.sink.mission_status(time, tag, mission_id, status, reason, buoys_found)


def live_objects(world: ZenoWorld) -> list[LiveObject]:
    """The buoys found, as live objects (kind is the colour)."""
    return [LiveObject(b.id, b.color, b.position.north, b.position.east) for b in world.objects.found]


def world_shapes(world: ZenoWorld) -> list[Shape]:
    """What ``--plot`` draws: safe area, buoy area, gate, buoys (found ones brighter), goals, surveys, track."""
    scenario = world.scenario
    safe = tuple((v.north, v.east) for v in scenario.safe_area.vertices)
    shapes = [
        Shape("safe_area", "line", (*safe, safe[0]), (1.0, 0.0, 0.0, 1.0), 0.1),
        Shape(
            "buoy_area",
            "circle",
            ((scenario.buoy_area_center.north, scenario.buoy_area_center.east),),
            (0.56, 0.7, 0.82, 0.2),
            scenario.buoy_area_radius,
        ),
        Shape(
            "gate", "points", tuple((b.position.north, b.position.east) for b in scenario.gate), _BUOY_RGBA["yellow"]
        ),
    ]
    found = {b.id for b in world.objects.found}
    for buoy in scenario.buoys:
        r, g, b, _ = _BUOY_RGBA.get(buoy.color, (0.5, 0.5, 0.5, 1.0))
        alpha = 1.0 if buoy.id in found else 0.35
        shapes.append(
            Shape(f"buoy/{buoy.id}", "points", ((buoy.position.north, buoy.position.east),), (r, g, b, alpha))
        )
    for k, mark in enumerate(world.marks):
        points = tuple((p.north, p.east) for p in mark.points)
        if mark.kind == "survey" and mark.center is not None and mark.radius is not None:
            shapes.append(
                Shape(
                    f"survey/{k}",
                    "circle",
                    ((mark.center.north, mark.center.east),),
                    (1.0, 0.5, 0.05, 0.25),
                    mark.radius,
                )
            )
        elif mark.kind == "goal":
            shapes.append(Shape(f"goal/{k}", "points", points[-1:], (0.17, 0.63, 0.17, 0.9), 0.5))
        else:
            shapes.append(Shape(f"{mark.kind}/{k}", "line", points, (0.89, 0.47, 0.76, 0.9), 0.08))
    track = tuple((p.north, p.east) for p in list(world.sim.track))
    if len(track) >= 2:
        shapes.append(Shape("track", "line", track, (0.0, 1.0, 1.0, 1.0), 0.05))
    return shapes
