"""Mission logs as a real ROS bag: ``/rosout``, odometry and the mission status, through the shared writer."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from .sim.vehicle import VehicleState

if TYPE_CHECKING:
    from mmframework.logs.mission_events import BagFormat
    from mmframework.logs.writer import BagWriter

ODOM_FRAME = "world_ned"
"""Odometry frame: x is north, y is east, yaw is NED (0 north, clockwise), as the simulator uses them."""


def _ns(seconds: float) -> int:
    return round(seconds * 1_000_000_000)


class Recorder(Protocol):
    """Where the world sends its logs."""

    def log(self, time: float, level: str, node: str, text: str) -> None:
        """A ``/rosout`` line."""

    def odometry(self, time: float, state: VehicleState) -> None:
        """A vehicle state sample."""

    def mission_status(
        self, time: float, tag: str, mission_id: int, status: str, reason: str, buoys_found: list[str]
    ) -> None:
        """A mission status change."""


class NullRecorder:
    """Records nothing (no ``--bag``)."""

    def log(self, time: float, level: str, node: str, text: str) -> None:
        """Drop the line."""

    def odometry(self, time: float, state: VehicleState) -> None:
        """Drop the sample."""

    def mission_status(
        self, time: float, tag: str, mission_id: int, status: str, reason: str, buoys_found: list[str]
    ) -> None:
        """Drop the status."""


class BagRecorder:
    """Writes to a ``BagWriter``; the bag appears at ``path`` only when :meth:`close` succeeds."""

    def __init__(self, path: Path, format: BagFormat = "ros2-mcap") -> None:
        """Open a new bag (rosbags is imported here, not when the plugin loads).

        Raises:
            BagError: the path exists, its suffix does not fit ``format``, or it cannot be created.
        """
        from mmframework.logs.writer import BagWriter

        self.writer: BagWriter = BagWriter(path, format=format)
        self.writer.open()

    def log(self, time: float, level: str, node: str, text: str) -> None:
        """Write a ``/rosout`` line."""
        self.writer.log(_ns(time), level, node, text)

    def odometry(self, time: float, state: VehicleState) -> None:
        """Write ``/odom``."""
        self.writer.odometry(
            _ns(time), state.north, state.east, state.yaw, state.speed, 0.0, ODOM_FRAME, yaw_rate=state.yaw_rate
        )

    def mission_status(
        self, time: float, tag: str, mission_id: int, status: str, reason: str, buoys_found: list[str]
    ) -> None:
        """Write ``/mission_status``."""
        self.writer.mission_status(_ns(time), tag, mission_id, status, reason, buoys_found)

    def close(self) -> Path:
        """Finish the bag and return its path."""
        return self.writer.close()

    def abort(self) -> None:
        """Discard the bag."""
        self.writer.abort()
