"""The path follower: the relative error to the next waypoint, and when a waypoint counts as reached."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from .geodesy import NE, wrap_angle
from .vehicle import RelativeError, VehicleState


@dataclass(frozen=True, slots=True)
class FollowerSettings:
    """When the follower counts a target as reached.

    Attributes:
        acceptance_radius: a waypoint within this distance (m) counts as reached.
        yaw_tolerance: a final yaw within this many radians counts as reached.
    """

    acceptance_radius: float = 0.3
    yaw_tolerance: float = math.radians(3.0)


class PathFollower:
    """Follows a waypoint list in order, then the final yaw if one is given."""

    def __init__(self, settings: FollowerSettings) -> None:
        """Create an idle follower."""
        self.settings = settings
        self._waypoints: tuple[NE, ...] = ()
        self._index = 0
        self._final_yaw: float | None = None
        self._done = True

    def follow(self, waypoints: Sequence[NE], final_yaw: float | None = None) -> None:
        """Start following ``waypoints``; ``final_yaw`` (radians) is held once the last one is reached."""
        self._waypoints = tuple(waypoints)
        self._index = 0
        self._final_yaw = final_yaw
        self._done = not self._waypoints and final_yaw is None

    def clear(self) -> None:
        """Drop the path (stop)."""
        self.follow(())

    @property
    def done(self) -> bool:
        """True when every waypoint and the final yaw are reached, or nothing is being followed."""
        return self._done

    @property
    def reached(self) -> int:
        """Waypoints reached so far."""
        return self._index

    @property
    def waypoints(self) -> tuple[NE, ...]:
        """The path being followed."""
        return self._waypoints

    def error(self, state: VehicleState) -> RelativeError | None:
        """The relative error to the next waypoint (or to the final yaw); None when done.

        Reached waypoints are skipped here, so one call can advance several in a dense path.
        """
        if self._done:
            return None
        radius = self.settings.acceptance_radius
        while self._index < len(self._waypoints):
            target = self._waypoints[self._index]
            dn = target.north - state.north
            de = target.east - state.east
            distance = math.hypot(dn, de)
            if distance > radius:
                return RelativeError(distance, wrap_angle(math.atan2(de, dn) - state.yaw))
            self._index += 1
        if self._final_yaw is not None:
            heading_error = wrap_angle(self._final_yaw - state.yaw)
            if abs(heading_error) > self.settings.yaw_tolerance:
                return RelativeError(0.0, heading_error)
        self._done = True
        return None
