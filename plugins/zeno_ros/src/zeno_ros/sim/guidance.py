"""The guidance manager: goals and surveys (lawnmower or spiral) as waypoint lists (thesis 6.1)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

from .geodesy import NE

PlanKind = Literal["goal", "survey", "path"]

DEFAULT_SPACING = 1.4
"""Transect and spiral spacing, m. Perception sees 1 m ahead, so every point of the area must lie within
about 0.7 m of the path for a buoy there to be recognised."""

SPIRAL_STEP = 0.5
"""Distance between consecutive spiral waypoints, m."""


@dataclass(frozen=True, slots=True)
class GuidancePlan:
    """Waypoints to reach in order, then an optional final yaw (radians).

    Attributes:
        kind: goal, survey or path (a list of points computed by a behaviour).
        waypoints: the points, in the local frame.
        final_yaw: yaw to hold after the last waypoint, or None.
        description: what the plan is, for logs.
    """

    kind: PlanKind
    waypoints: tuple[NE, ...]
    final_yaw: float | None = None
    description: str = ""


def lawnmower(center: NE, radius: float, spacing: float, start: NE) -> tuple[NE, ...]:
    """Transects covering the circle, entered from outside at the end nearest ``start``.

    Transects run east-west. Each covers a strip ``spacing`` wide and is long enough to span the
    widest chord of its strip, so every point of the disc lies within ``spacing / 2`` of a transect.
    """
    _check_area(radius, spacing)
    count = max(1, math.ceil(2.0 * radius / spacing))
    step = 2.0 * radius / count
    offsets = [-radius + step * (k + 0.5) for k in range(count)]
    if start.north > center.north:
        offsets.reverse()
    west_first = start.east <= center.east
    points: list[NE] = []
    for k, offset in enumerate(offsets):
        low, high = offset - step / 2.0, offset + step / 2.0
        nearest = 0.0 if low <= 0.0 <= high else min(abs(low), abs(high))
        half = math.sqrt(max(0.0, radius * radius - nearest * nearest))
        west = NE(center.north + offset, center.east - half)
        east = NE(center.north + offset, center.east + half)
        forward = west_first == (k % 2 == 0)
        points.extend((west, east) if forward else (east, west))
    return tuple(points)


def spiral(center: NE, radius: float, spacing: float, step: float = SPIRAL_STEP) -> tuple[NE, ...]:
    """An Archimedean spiral from the centre, arms ``spacing`` apart, closed by one full circle.

    The spiral grows to ``radius - spacing / 2`` and then circles once at that radius, so the outer
    band of the disc, which a bare spiral leaves half covered, is within ``spacing / 2`` of the path.
    """
    _check_area(radius, spacing)
    growth = spacing / (2.0 * math.pi)  # radius gained per radian
    outer = max(radius - spacing / 2.0, step)
    points = [center]
    theta = 0.0
    rho = 0.0
    while rho < outer:
        theta += step / max(rho, step)
        rho = min(outer, growth * theta)
        points.append(NE(center.north + rho * math.cos(theta), center.east + rho * math.sin(theta)))
    end = theta + 2.0 * math.pi
    while theta < end:
        theta = min(end, theta + step / outer)
        points.append(NE(center.north + outer * math.cos(theta), center.east + outer * math.sin(theta)))
    return tuple(points)


def _check_area(radius: float, spacing: float) -> None:
    if radius <= 0 or spacing <= 0:
        msg = f"survey radius and spacing must be positive, got radius={radius}, spacing={spacing}"
        raise ValueError(msg)


class GuidanceManager:
    """Builds plans for the two guidance actions, goal and survey, and for computed paths."""

    def __init__(self, spacing: float = DEFAULT_SPACING) -> None:
        """Create a guidance manager.

        Args:
            spacing: transect/spiral spacing for surveys, m.
        """
        if spacing <= 0:
            msg = f"survey spacing must be positive, got {spacing}"
            raise ValueError(msg)
        self.spacing = spacing

    def goal(self, target: NE, yaw: float | None = None) -> GuidancePlan:
        """A straight line to ``target``, then ``yaw`` (radians) if given."""
        return GuidancePlan("goal", (target,), yaw, "goal")

    def survey(self, center: NE, radius: float, *, spiral_pattern: bool, start: NE) -> GuidancePlan:
        """A survey of the disc at ``center``: a spiral from the centre, or a lawnmower from outside."""
        if spiral_pattern:
            return GuidancePlan("survey", spiral(center, radius, self.spacing), None, "spiral survey")
        return GuidancePlan("survey", lawnmower(center, radius, self.spacing, start), None, "lawnmower survey")

    def path(self, points: Sequence[NE], description: str = "path") -> GuidancePlan:
        """A list of computed points (gate crossing, moves around a buoy)."""
        return GuidancePlan("path", tuple(points), None, description)
