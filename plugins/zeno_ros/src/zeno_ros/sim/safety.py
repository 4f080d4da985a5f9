"""The safe area: a polygon the vehicle's goals and paths must stay inside (thesis 6.3, limits)."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from .geodesy import NE


@dataclass(frozen=True, slots=True)
class SafeArea:
    """A simple polygon in the local frame; the boundary itself counts as inside."""

    vertices: tuple[NE, ...]

    def __post_init__(self) -> None:
        if len(self.vertices) < 3:
            msg = f"a safe area needs at least 3 vertices, got {len(self.vertices)}"
            raise ValueError(msg)

    def contains(self, point: NE) -> bool:
        """Whether ``point`` lies inside the polygon (even-odd rule, edges included)."""
        inside = False
        n = len(self.vertices)
        for i in range(n):
            a = self.vertices[i]
            b = self.vertices[(i + 1) % n]
            if _on_segment(point, a, b):
                return True
            if (a.east > point.east) != (b.east > point.east):
                north_at = a.north + (point.east - a.east) * (b.north - a.north) / (b.east - a.east)
                if point.north < north_at:
                    inside = not inside
        return inside

    def first_outside(self, points: Iterable[NE]) -> NE | None:
        """The first of ``points`` outside the area, or None when all are inside."""
        for point in points:
            if not self.contains(point):
                return point
        return None


def rectangle(south_west: NE, north_east: NE) -> SafeArea:
    """An axis-aligned rectangular safe area."""
    return SafeArea(
        (
            south_west,
            NE(north_east.north, south_west.east),
            north_east,
            NE(south_west.north, north_east.east),
        )
    )


def _on_segment(p: NE, a: NE, b: NE, tol: float = 1e-9) -> bool:
    cross = (b.north - a.north) * (p.east - a.east) - (b.east - a.east) * (p.north - a.north)
    if abs(cross) > tol * max(1.0, a.distance_to(b)):
        return False
    return (min(a.north, b.north) - tol <= p.north <= max(a.north, b.north) + tol) and (
        min(a.east, b.east) - tol <= p.east <= max(a.east, b.east) + tol
    )
