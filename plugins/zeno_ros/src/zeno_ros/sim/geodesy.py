"""Flat-earth conversion between geodetic coordinates and a local north-east frame around an origin."""

from __future__ import annotations

import math
from dataclasses import dataclass

EARTH_RADIUS_M = 6_378_137.0
"""WGS-84 equatorial radius; a flat-earth frame is accurate to centimetres over a few hundred metres."""


@dataclass(frozen=True, slots=True)
class GeoPoint:
    """A geodetic position in decimal degrees."""

    latitude: float
    longitude: float


@dataclass(frozen=True, slots=True)
class NE:
    """A position in the local NED frame (down is always 0 here), in metres from the origin."""

    north: float
    east: float

    def distance_to(self, other: NE) -> float:
        """Euclidean distance in metres."""
        return math.hypot(other.north - self.north, other.east - self.east)

    def bearing_to(self, other: NE) -> float:
        """Bearing to ``other`` in radians, NED convention: 0 is north, positive turns towards east."""
        return math.atan2(other.east - self.east, other.north - self.north)

    def offset(self, distance: float, bearing: float) -> NE:
        """The point ``distance`` metres away along ``bearing`` (radians, NED)."""
        return NE(self.north + distance * math.cos(bearing), self.east + distance * math.sin(bearing))


@dataclass(frozen=True, slots=True)
class LocalFrame:
    """A local tangent plane at ``origin``; north and east grow with latitude and longitude."""

    origin: GeoPoint

    def to_local(self, point: GeoPoint) -> NE:
        """Geodetic to local metres."""
        lat0 = math.radians(self.origin.latitude)
        north = math.radians(point.latitude - self.origin.latitude) * EARTH_RADIUS_M
        east = math.radians(point.longitude - self.origin.longitude) * EARTH_RADIUS_M * math.cos(lat0)
        return NE(north, east)

    def to_geo(self, point: NE) -> GeoPoint:
        """Local metres to geodetic."""
        lat0 = math.radians(self.origin.latitude)
        latitude = self.origin.latitude + math.degrees(point.north / EARTH_RADIUS_M)
        longitude = self.origin.longitude + math.degrees(point.east / (EARTH_RADIUS_M * math.cos(lat0)))
        return GeoPoint(latitude, longitude)


def wrap_angle(angle: float) -> float:
    """``angle`` in radians wrapped to [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
