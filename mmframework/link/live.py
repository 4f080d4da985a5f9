"""What a world offers to be served live over a link (``mmf vehicle VEHICLE --ros``): transport-neutral data only.

The vehicle-side server of a transport (``ros1.vehicle_side``) attaches a ``VehicleSink`` to the world and
turns what the world sends it into messages; ``shapes()`` is the map (safe area, buoys, goals, track) in
neutral form, drawn as RViz markers by the ROS server.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal, Protocol, runtime_checkable


@dataclass(frozen=True, slots=True)
class LiveObject:
    """A mission object the vehicle knows (e.g. a buoy found): id, kind (colour) and position (north, east)."""

    id: str
    kind: str
    north: float
    east: float


@dataclass(frozen=True, slots=True)
class Shape:
    """Something on the map, in the local frame (x north, y east, metres).

    Attributes:
        name: group name (RViz marker namespace), e.g. ``safe_area``.
        kind: ``line`` (a polyline; closed for a polygon), ``points``, ``circle`` (``points[0]`` and ``radius``).
        points: (north, east) pairs.
        color: red, green, blue, alpha in 0..1.
        radius: circle radius or point size, m.
    """

    name: str
    kind: Literal["line", "points", "circle"]
    points: tuple[tuple[float, float], ...]
    color: tuple[float, float, float, float]
    radius: float = 0.3


class VehicleSink(Protocol):
    """Where a live world sends what the vehicle does; times are the world's seconds."""

    def log(self, time: float, level: str, node: str, text: str) -> None:
        """A log line of a vehicle node."""

    def odometry(self, time: float, north: float, east: float, yaw: float, speed: float, yaw_rate: float) -> None:
        """The vehicle's pose and speed."""

    def mission_status(
        self, time: float, tag: str, mission_id: int, status: str, reason: str, buoys_found: list[str]
    ) -> None:
        """A mission status change."""

    def objects(self, time: float, tag: str, mission_id: int, objects: Sequence[LiveObject]) -> None:
        """The mission objects, after they changed."""


@runtime_checkable
class LiveWorld(Protocol):
    """A world that a vehicle-side server can run live."""

    def attach(self, sink: VehicleSink | None) -> None:
        """Send everything to ``sink`` from now on (None: stop sending)."""

    def accept_start(self, tag: str, fields: Mapping[str, Any]) -> None:
        """The next mission of ``tag`` runs with these start-message fields (raises ``MmfError`` when invalid)."""

    def publish_state(self) -> None:
        """Send the current odometry now (the server calls it while idle, as a heartbeat)."""

    def shapes(self) -> list[Shape]:
        """The map as it is now."""

    def set_pace(self, speed: float) -> None:
        """Run ``speed`` times faster than wall time; 0 runs as fast as possible."""

    def stop(self, reason: str = "stop requested") -> bool:
        """Stop the guidance and abort the running mission."""

    def stop_requested(self) -> bool:
        """Whether a stop aborted the running mission."""
