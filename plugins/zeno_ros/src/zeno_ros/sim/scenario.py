"""The scenario: geodetic origin, buoys, gate, buoy area and safe area, loaded from YAML.

Points are given either geodetically (``latitude``/``longitude``) or in local metres
(``north``/``east`` from the origin). The pydantic models are the YAML boundary; the simulator works
on the frozen :class:`Scenario` built from them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib.resources import as_file, files
from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field, model_validator

from .geodesy import NE, GeoPoint, LocalFrame
from .perception import Buoy, PerceptionSettings
from .safety import SafeArea
from .vehicle import VehicleLimits

GATE_COLOR = "yellow"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class GeoModel(_Strict):
    latitude: float = Field(ge=-90, le=90, description="Latitude, decimal degrees.")
    longitude: float = Field(ge=-180, le=180, description="Longitude, decimal degrees.")


class PointModel(_Strict):
    latitude: float | None = Field(None, ge=-90, le=90, description="Latitude, decimal degrees.")
    longitude: float | None = Field(None, ge=-180, le=180, description="Longitude, decimal degrees.")
    north: float | None = Field(None, description="Metres north of the origin.")
    east: float | None = Field(None, description="Metres east of the origin.")

    @model_validator(mode="after")
    def _one_pair(self) -> PointModel:
        geo = self.latitude is not None or self.longitude is not None
        local = self.north is not None or self.east is not None
        if geo == local:
            msg = "give either latitude and longitude, or north and east"
            raise ValueError(msg)
        if geo and (self.latitude is None or self.longitude is None):
            msg = "latitude and longitude go together"
            raise ValueError(msg)
        if local and (self.north is None or self.east is None):
            msg = "north and east go together"
            raise ValueError(msg)
        return self

    def to_local(self, frame: LocalFrame) -> NE:
        """The point in the local frame."""
        if self.latitude is not None and self.longitude is not None:
            return frame.to_local(GeoPoint(self.latitude, self.longitude))
        assert self.north is not None and self.east is not None
        return NE(self.north, self.east)


class BuoyModel(PointModel):
    color: str = Field(description="Colour, lowercase (red, black, white, ...).", pattern=r"^[a-z]+$")
    id: str | None = Field(None, description="Unique id; defaults to '<colour>-<index>'.")


class AreaModel(PointModel):
    radius: float = Field(gt=0, description="Radius, m.")


class PoseModel(PointModel):
    yaw: float = Field(0.0, description="Heading, degrees clockwise from north.")


class VehicleModel(_Strict):
    max_speed: float = Field(1.0, gt=0, le=5, description="Surge speed limit, m/s.")
    max_yaw_rate: float = Field(60.0, gt=0, le=360, description="Yaw-rate limit, degrees/s.")
    acceptance_radius: float = Field(0.3, gt=0, le=2, description="Waypoint acceptance radius, m.")


class PerceptionModel(_Strict):
    range_m: float = Field(1.0, gt=0, description="Recognition range, m (thesis: 1).")
    fov_deg: float = Field(120.0, gt=0, le=360, description="Field of view on the nose, degrees (thesis: 120).")
    miss_probability: float = Field(0.0, ge=0, le=1, description="Chance of missing a buoy per encounter.")
    position_noise_m: float = Field(0.0, ge=0, description="Std. dev. of reported buoy positions, m.")


class ScenarioFile(_Strict):
    """The scenario YAML."""

    origin: GeoModel = Field(description="Geodetic origin of the local NED frame.")
    start: PoseModel = Field(default_factory=lambda: PoseModel(north=0.0, east=0.0), description="Vehicle start pose.")
    safe_area: list[PointModel] = Field(min_length=3, description="Polygon the mission must stay in.")
    gate: list[PointModel] = Field(min_length=2, max_length=2, description="The two yellow gate buoys.")
    buoy_area: AreaModel = Field(description="Where the buoy field is (drawn in plots).")
    buoys: list[BuoyModel] = Field(default_factory=list, description="The buoy field.")
    vehicle: VehicleModel = Field(default_factory=VehicleModel, description="Vehicle limits.")
    perception: PerceptionModel = Field(default_factory=PerceptionModel, description="Simulated camera.")
    survey_spacing: float = Field(1.4, gt=0, le=2.0, description="Transect/spiral spacing, m (<= 2 x range).")
    time_step: float = Field(0.05, gt=0, le=0.5, description="Simulation step, s.")

    @model_validator(mode="after")
    def _unique_ids(self) -> ScenarioFile:
        seen: set[str] = set()
        for i, buoy in enumerate(self.buoys):
            name = buoy.id or f"{buoy.color}-{i}"
            if name in seen:
                msg = f"duplicate buoy id {name!r}"
                raise ValueError(msg)
            seen.add(name)
        return self


@dataclass(frozen=True, slots=True)
class StartPose:
    """Where the vehicle starts; yaw in radians (NED)."""

    north: float
    east: float
    yaw: float


@dataclass(frozen=True, slots=True)
class Scenario:
    """The world the simulator runs in, in the local frame.

    Attributes:
        frame: the local frame around the geodetic origin.
        safe_area: polygon every goal and path point must stay in.
        gate: the two yellow gate buoys.
        buoys: the buoy field (the map-area missions must find all of these).
        buoy_area_center: centre of the buoy area.
        buoy_area_radius: its radius, m.
        start: vehicle start pose.
        limits: vehicle limits.
        perception: simulated camera settings (seeded by the world's seed).
        survey_spacing: transect/spiral spacing, m.
        acceptance_radius: waypoint acceptance radius, m.
        time_step: simulation step, s.
        source: the YAML file it came from, if any.
    """

    frame: LocalFrame
    safe_area: SafeArea
    gate: tuple[Buoy, Buoy]
    buoys: tuple[Buoy, ...]
    buoy_area_center: NE
    buoy_area_radius: float
    start: StartPose
    limits: VehicleLimits
    perception: PerceptionSettings
    survey_spacing: float
    acceptance_radius: float
    time_step: float
    source: Path | None = None

    @property
    def all_buoys(self) -> tuple[Buoy, ...]:
        """Gate buoys and the buoy field."""
        return (*self.gate, *self.buoys)


def build_scenario(model: ScenarioFile, *, seed: int = 0, source: Path | None = None) -> Scenario:
    """The simulator's scenario from a validated file."""
    frame = LocalFrame(GeoPoint(model.origin.latitude, model.origin.longitude))
    gate = tuple(Buoy(f"gate-{i}", GATE_COLOR, p.to_local(frame)) for i, p in enumerate(model.gate))
    buoys = tuple(Buoy(b.id or f"{b.color}-{i}", b.color, b.to_local(frame)) for i, b in enumerate(model.buoys))
    start = model.start.to_local(frame)
    p = model.perception
    return Scenario(
        frame=frame,
        safe_area=SafeArea(tuple(v.to_local(frame) for v in model.safe_area)),
        gate=(gate[0], gate[1]),
        buoys=buoys,
        buoy_area_center=model.buoy_area.to_local(frame),
        buoy_area_radius=model.buoy_area.radius,
        start=StartPose(start.north, start.east, math.radians(model.start.yaw)),
        limits=VehicleLimits(max_speed=model.vehicle.max_speed, max_yaw_rate=math.radians(model.vehicle.max_yaw_rate)),
        perception=PerceptionSettings(p.range_m, p.fov_deg, p.miss_probability, p.position_noise_m, seed),
        survey_spacing=model.survey_spacing,
        acceptance_radius=model.vehicle.acceptance_radius,
        time_step=model.time_step,
        source=source,
    )


def default_scenario_path() -> Path:
    """The bundled RAMI-like scenario (package data)."""
    with as_file(files("zeno_ros") / "scenarios" / "default.yaml") as path:
        return Path(path)


def load_scenario(path: Path | None = None, *, seed: int = 0) -> Scenario:
    """Load a scenario YAML (the bundled one when ``path`` is None).

    Raises:
        ScenarioError: the first problem, as ``file:line: field: message``.
    """
    from ..errors import ScenarioError
    from ..yamlfiles import load_yaml_model

    source = path if path is not None else default_scenario_path()
    model = load_yaml_model(source, ScenarioFile, ScenarioError)
    return build_scenario(model, seed=seed, source=source)
