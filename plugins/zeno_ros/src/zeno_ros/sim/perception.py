"""Simulated perception: a buoy is recognised, colour included, when close and in front (thesis 6.3).

The thesis's perception has no uncertainty. For fault-injection tests a miss probability (per encounter:
one draw each time a buoy enters the field of view) and Gaussian position noise can be switched on;
both are seeded and off by default.
"""

from __future__ import annotations

import math
import random
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from .geodesy import NE, wrap_angle
from .vehicle import VehicleState


@dataclass(frozen=True, slots=True)
class Buoy:
    """A buoy of the world: an id, a colour and a position."""

    id: str
    color: str
    position: NE


@dataclass(frozen=True, slots=True)
class PerceptionSettings:
    """How the simulated camera behaves.

    Attributes:
        range_m: a buoy closer than this is visible, m (thesis: 1).
        fov_deg: field of view centred on the nose, degrees (thesis: 120).
        miss_probability: chance of not recognising a buoy at each encounter (0 = never misses).
        position_noise_m: standard deviation of the reported position, m (0 = exact).
        seed: seed of the fault-injection random generator.
    """

    range_m: float = 1.0
    fov_deg: float = 120.0
    miss_probability: float = 0.0
    position_noise_m: float = 0.0
    seed: int = 0

    def __post_init__(self) -> None:
        if self.range_m <= 0 or not 0 < self.fov_deg <= 360:
            msg = f"perception range must be positive and fov in (0, 360], got {self}"
            raise ValueError(msg)
        if not 0.0 <= self.miss_probability <= 1.0 or self.position_noise_m < 0:
            msg = f"miss_probability must be in [0, 1] and position_noise_m >= 0, got {self}"
            raise ValueError(msg)


@dataclass(frozen=True, slots=True)
class Detection:
    """A buoy recognised by perception, with the position perception reports."""

    buoy: Buoy
    position: NE
    time: float


class Perception:
    """Reports each buoy the first time it is recognised."""

    def __init__(self, settings: PerceptionSettings, buoys: Sequence[Buoy]) -> None:
        """Create the perception node for ``buoys``."""
        self.settings = settings
        self._buoys = tuple(buoys)
        self._range2 = settings.range_m**2
        self._half_fov = math.radians(settings.fov_deg) / 2.0
        self._random = random.Random(settings.seed)
        self._in_view: set[str] = set()
        self._seen: set[str] = set()

    def visible(self, state: VehicleState, buoy: Buoy) -> bool:
        """Whether ``buoy`` is within range and the field of view of the vehicle."""
        dn = buoy.position.north - state.north
        de = buoy.position.east - state.east
        if dn * dn + de * de >= self._range2:
            return False
        return abs(wrap_angle(math.atan2(de, dn) - state.yaw)) <= self._half_fov

    def observe(self, state: VehicleState, time: float) -> list[Detection]:
        """Buoys recognised for the first time at this step."""
        found: list[Detection] = []
        for buoy in self._buoys:
            if buoy.id in self._seen:
                continue
            if not self.visible(state, buoy):
                self._in_view.discard(buoy.id)
                continue
            if buoy.id in self._in_view:
                continue  # this encounter was already drawn and missed
            self._in_view.add(buoy.id)
            if self.settings.miss_probability and self._random.random() < self.settings.miss_probability:
                continue
            self._seen.add(buoy.id)
            found.append(Detection(buoy, self._perceived(buoy.position), time))
        return found

    def forget(self, buoy_ids: Iterable[str] | None = None) -> None:
        """Let these buoys (all when None) be recognised again, e.g. after the mission objects dropped them."""
        if buoy_ids is None:
            self._seen.clear()
            self._in_view.clear()
            return
        for buoy_id in buoy_ids:
            self._seen.discard(buoy_id)
            self._in_view.discard(buoy_id)

    def mark_seen(self, buoy_ids: Iterable[str]) -> None:
        """Treat these buoys as recognised already (a resumed session's mission objects)."""
        self._seen.update(buoy_ids)

    def _perceived(self, position: NE) -> NE:
        sigma = self.settings.position_noise_m
        if not sigma:
            return position
        return NE(position.north + self._random.gauss(0.0, sigma), position.east + self._random.gauss(0.0, sigma))
