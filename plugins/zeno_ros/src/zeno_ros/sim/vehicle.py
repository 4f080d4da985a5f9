"""Zeno's planar kinematic model: it turns a relative error into speed and yaw rate within its limits."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .geodesy import NE, wrap_angle


@dataclass(frozen=True, slots=True)
class VehicleLimits:
    """Actuation limits and controller gains of the kinematic model.

    Attributes:
        max_speed: surge speed limit, m/s.
        max_yaw_rate: yaw-rate limit, rad/s.
        heading_gain: yaw rate per radian of heading error, 1/s.
        slow_radius: distance under which the vehicle slows down linearly, m.
    """

    max_speed: float = 1.0
    max_yaw_rate: float = math.radians(60.0)
    heading_gain: float = 2.5
    slow_radius: float = 0.6

    def __post_init__(self) -> None:
        if self.max_speed <= 0 or self.max_yaw_rate <= 0 or self.heading_gain <= 0 or self.slow_radius <= 0:
            msg = f"vehicle limits must be positive, got {self}"
            raise ValueError(msg)


@dataclass(frozen=True, slots=True)
class RelativeError:
    """What the path follower hands the vehicle: how far, and how much to turn.

    Attributes:
        distance: metres to the next waypoint (0 when only the yaw is controlled).
        heading_error: radians to turn, wrapped to [-pi, pi).
    """

    distance: float
    heading_error: float


@dataclass(slots=True)
class VehicleState:
    """Pose and rates of the vehicle; yaw in radians, NED convention (0 north, positive towards east)."""

    north: float = 0.0
    east: float = 0.0
    yaw: float = 0.0
    speed: float = 0.0
    yaw_rate: float = 0.0

    @property
    def position(self) -> NE:
        """The current position."""
        return NE(self.north, self.east)


class ZenoVehicle:
    """Integrates the kinematics with a fixed step; drives the relative error it is given to zero."""

    def __init__(self, limits: VehicleLimits, state: VehicleState | None = None) -> None:
        """Create the vehicle.

        Args:
            limits: speed and yaw-rate limits and gains.
            state: initial state (at the origin facing north when None).
        """
        self.limits = limits
        self.state = state if state is not None else VehicleState()

    def control(self, error: RelativeError | None, dt: float) -> None:
        """Advance ``dt`` seconds towards cancelling ``error``; with no error the vehicle holds still."""
        s = self.state
        lim = self.limits
        if error is None:
            s.speed = 0.0
            s.yaw_rate = 0.0
            return
        yaw_rate = lim.heading_gain * error.heading_error
        # Never overshoot the commanded heading within one step, whatever the gain.
        max_step = abs(error.heading_error) / dt
        yaw_rate = max(-lim.max_yaw_rate, min(lim.max_yaw_rate, yaw_rate))
        yaw_rate = max(-max_step, min(max_step, yaw_rate))
        # Slow down when pointing away from the waypoint, so the vehicle turns almost in place.
        alignment = math.cos(error.heading_error)
        speed = lim.max_speed * max(0.0, alignment) ** 3 * min(1.0, error.distance / lim.slow_radius)
        s.yaw = wrap_angle(s.yaw + yaw_rate * dt)
        s.north += speed * math.cos(s.yaw) * dt
        s.east += speed * math.sin(s.yaw) * dt
        s.speed = speed
        s.yaw_rate = yaw_rate

    def stop(self) -> None:
        """Zero the rates (the stop command)."""
        self.state.speed = 0.0
        self.state.yaw_rate = 0.0
