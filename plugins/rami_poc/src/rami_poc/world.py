"""The World of thesis 5.1.2: a logical state machine of what the PoC vehicle knows about the RAMI area.

Two layers. A ``Scenario`` (pydantic, loaded from YAML) is the ground truth: where the waypoint, the gate
buoys, the coloured buoys, the pipeline structures and the main pipe really are. The ``World`` is the
vehicle's side: its coordinates, sensors and the knowledge the operations acquire (buoys, gate, pipelines,
interesting points, main pipe), plus the physical changes it makes (a closed valve, a grabbed ring).

Behaviours call the World's methods and report in natural language; the World itself never logs. Sensor
readings carry seeded noise and may miss (``detection_probability``), so a seed gives one reproducible run.
"""

from __future__ import annotations

import math
import random
from collections.abc import Mapping
from dataclasses import dataclass, field
from importlib.resources import as_file, files
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from mmframework.bt.clock import SimulatedClock
from mmframework.errors import MmfError

Vector = tuple[float, float, float]
"""A position in the NED frame: north, east, down (metres)."""

Colour = Literal["yellow", "red", "green", "blue", "black", "white", "orange"]
RingState = Literal["untouched", "touched", "grabbed"]
PipeSide = Literal["left", "right"]


class ScenarioError(MmfError):
    """A scenario file that does not load or validate."""


# --------------------------------------------------------------------------- scenario (ground truth)


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class VehicleSettings(_Model):
    start: Vector = Field((0.0, 0.0, 2.0), description="Start position (NED, m).")
    speed: float = Field(1.0, gt=0, description="Cruise speed, m/s.")
    ascent_rate: float = Field(0.5, gt=0, description="Vertical speed when surfacing, m/s.")


class ReceiverSettings(_Model):
    waypoint: Vector | None = Field(None, description="Waypoint the UAV sends; null when nothing is sent.")
    lost_messages: int = Field(0, ge=0, description="Messages lost before one gets through (transient failures).")


class GateSettings(_Model):
    buoys: list[Vector] = Field(default_factory=list, max_length=2, description="The yellow buoys of the gate.")


class AreaObject(_Model):
    position: Vector = Field(description="Where the object is (NED, m).")
    colour: Colour | None = Field(None, description="Buoy colour; null for a sonar contact that is no buoy.")


class BuoyAreaSettings(_Model):
    objects: list[AreaObject] = Field(default_factory=list, description="What the sonar can detect in the area.")


class Damage(_Model):
    width_cm: float = Field(gt=0, description="Width of the red damage marker.")
    height_cm: float = Field(gt=0, description="Height of the red damage marker.")


class PipeSettings(_Model):
    damage: Damage | None = Field(None, description="The red damage marker on this yellow pipe, if any.")


class PipelineSettings(_Model):
    id: int = Field(ge=0, description="Black number on the red console marker.")
    position: Vector = Field(description="Position of the manipulation console (NED, m).")
    left: PipeSettings = Field(default_factory=PipeSettings, description="Left yellow pipe.")
    right: PipeSettings = Field(default_factory=PipeSettings, description="Right yellow pipe.")
    valve_stuck: bool = Field(False, description="The valve of the damaged pipe cannot be turned.")
    ring_stuck: bool = Field(False, description="The ring cannot be removed from its housing.")


class PipelinesSettings(_Model):
    given_id: int | None = Field(None, description="ID of the pipeline to inspect when no parameter gives one.")
    structures: list[PipelineSettings] = Field(default_factory=list, description="Pipeline structures.")

    @model_validator(mode="after")
    def _unique_ids(self) -> PipelinesSettings:
        ids = [s.id for s in self.structures]
        if len(ids) != len(set(ids)):
            msg = f"pipeline IDs must be unique, got {ids}"
            raise ValueError(msg)
        return self


class Marker(_Model):
    colour: Literal["red", "green"] = Field(description="Marker colour.")
    at: float = Field(ge=0, description="Distance from the start end along the pipe, m.")


class MainPipeSettings(_Model):
    start: Vector = Field(description="The end the vehicle finds first (NED, m).")
    end: Vector = Field(description="The other end (NED, m).")
    markers: list[Marker] = Field(default_factory=list, description="Coloured markers along the pipe.")

    @model_validator(mode="after")
    def _markers_on_pipe(self) -> MainPipeSettings:
        length = _distance(self.start, self.end)
        for marker in self.markers:
            if marker.at > length:
                msg = f"marker at {marker.at} m lies beyond the pipe's length of {length:.1f} m"
                raise ValueError(msg)
        return self


class Scenario(_Model):
    """Where everything is. Loaded from a scenario YAML; never changed by the mission."""

    description: str = Field("", description="What this scenario shows.")
    vehicle: VehicleSettings = Field(default_factory=VehicleSettings, description="The vehicle.")
    sensor_noise: float = Field(0.2, ge=0, description="Standard deviation of position readings, m.")
    detection_probability: float = Field(
        1.0, gt=0, le=1, description="Chance that a survey sweep detects an object that is there."
    )
    receiver: ReceiverSettings = Field(default_factory=ReceiverSettings, description="The CATL link.")
    gate: GateSettings = Field(default_factory=GateSettings, description="The gate.")
    buoy_area: BuoyAreaSettings = Field(default_factory=BuoyAreaSettings, description="The coloured buoy area.")
    pipelines: PipelinesSettings = Field(default_factory=PipelinesSettings, description="Pipeline structures.")
    main_pipe: MainPipeSettings | None = Field(None, description="The main pipe; null when there is none.")


SCENARIOS = ("default", "empty_area", "no_pipeline", "murky_water", "deep_start")
"""Bundled scenarios (``rami_poc/scenarios/<name>.yaml``)."""


def scenario_path(name: str = "default") -> Path:
    """The file of a bundled scenario.

    Raises:
        ScenarioError: no bundled scenario has this name.
    """
    if name not in SCENARIOS:
        msg = f"unknown scenario {name!r} (bundled: {', '.join(SCENARIOS)})"
        raise ScenarioError(msg)
    with as_file(files("rami_poc") / "scenarios" / f"{name}.yaml") as path:
        return Path(path)


def load_scenario(path: Path) -> Scenario:
    """Read a scenario YAML (``yaml.safe_load``) into a validated ``Scenario``.

    Raises:
        ScenarioError: the file is missing, not YAML, or does not fit the scenario model; the message names
            the file and the first bad field.
    """
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ScenarioError(f"{path}: scenario file not found") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f":{mark.line + 1}" if mark is not None else ""
        raise ScenarioError(f"{path}{line}: invalid YAML: {getattr(exc, 'problem', None) or exc}") from None
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ScenarioError(f"{path}: a scenario is a mapping, got {type(data).__name__}")
    try:
        return Scenario.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first["loc"]) or "(top)"
        more = f" (and {exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
        raise ScenarioError(f"{path}: {where}: {first['msg']}{more}") from None


# --------------------------------------------------------------------------- the vehicle's knowledge


@dataclass
class Sensors:
    """Which sensors are on."""

    camera: bool = False
    sonar: bool = False
    receiver: bool = False


@dataclass
class Buoy:
    """A buoy the vehicle found: colour, estimated position and whether its image was acquired."""

    colour: str
    position: Vector
    image: bool = False


@dataclass
class Gate:
    """The gate, known once both yellow buoys are."""

    left: Vector
    right: Vector

    @property
    def centre(self) -> Vector:
        """Midpoint between the two buoys."""
        return _midpoint(self.left, self.right)


@dataclass
class Pipe:
    """One of the two yellow pipes of a known pipeline structure."""

    side: PipeSide
    inspected: bool = False
    damage: Damage | None = None


@dataclass
class Pipeline:
    """A pipeline structure the vehicle found, identified by its console marker."""

    console_marker: int
    position: Vector
    pipes: list[Pipe] = field(default_factory=lambda: [Pipe("left"), Pipe("right")])
    image: bool = True

    @property
    def damaged_pipe(self) -> Pipe | None:
        """The pipe whose damage marker was found, if any."""
        return next((p for p in self.pipes if p.damage is not None), None)


@dataclass
class MainPipe:
    """The main pipe: the end the vehicle found and the markers it read."""

    end: Vector
    followed: bool = False
    markers: list[Marker] = field(default_factory=list)


@dataclass
class World:
    """The PoC vehicle's world: coordinates, sensors and knowledge, over a ground-truth scenario.

    Args:
        scenario: the ground truth.
        seed: seeds sensor noise and missed detections.
        clock: the mission clock (the executor advances it, leaves read it).
    """

    scenario: Scenario
    seed: int = 0
    clock: SimulatedClock = field(default_factory=SimulatedClock)
    # Coordinates
    position: Vector = (0.0, 0.0, 0.0)
    waypoints: list[Vector] = field(default_factory=list)
    path: list[Vector] = field(default_factory=list)
    # Sensors and knowledge
    sensors: Sensors = field(default_factory=Sensors)
    buoys: list[Buoy] = field(default_factory=list)
    gate: Gate | None = None
    pipelines: list[Pipeline] = field(default_factory=list)
    target_pipeline: Pipeline | None = None
    interesting_points: list[Vector] = field(default_factory=list)
    main_pipe: MainPipe | None = None
    # Physical changes the vehicle made
    valve_closed: bool = False
    ring: RingState = "untouched"
    ring_on_board: bool = False
    messages_lost: int = 0

    def __post_init__(self) -> None:
        self.rng = random.Random(self.seed)
        self.position = self.scenario.vehicle.start

    # ------------------------------------------------------------------ sensing helpers

    def _measure(self, truth: Vector) -> Vector:
        sigma = self.scenario.sensor_noise
        return (
            round(truth[0] + self.rng.gauss(0, sigma), 1),
            round(truth[1] + self.rng.gauss(0, sigma), 1),
            round(max(0.0, truth[2] + self.rng.gauss(0, sigma)), 1),
        )

    def _detected(self) -> bool:
        return self.rng.random() < self.scenario.detection_probability

    def travel_time(self, path: list[Vector]) -> float:
        """Seconds the vehicle needs to follow ``path`` from where it is."""
        return path_length(self.position, path) / self.scenario.vehicle.speed

    # ------------------------------------------------------------------ TBM-1: waypoint and gate

    def receive_waypoint(self) -> Vector | None:
        """Listen on the receiver; the waypoint when a message gets through, else None."""
        self.sensors.receiver = True
        settings = self.scenario.receiver
        if settings.waypoint is None:
            return None
        if self.messages_lost < settings.lost_messages:
            self.messages_lost += 1
            return None
        self.waypoints = [settings.waypoint]
        return settings.waypoint

    @property
    def target_acquired(self) -> bool:
        """A waypoint was received."""
        return bool(self.waypoints)

    def plan_path_to_waypoint(self) -> list[Vector] | None:
        """A straight path to the received waypoint, or None without one."""
        if not self.waypoints:
            return None
        self.path = [self.waypoints[0]]
        return self.path

    def follow_path(self) -> Vector:
        """Move along the planned path; the vehicle ends at its last point."""
        if self.path:
            self.position = self.path[-1]
            self.path = []
        return self.position

    @property
    def yellow_buoys(self) -> int:
        """Yellow buoys found so far (0..2)."""
        return min(2, sum(1 for b in self.buoys if b.colour == "yellow"))

    def search_yellow_buoy(self) -> Buoy | None:
        """One survey sweep with sonar and camera: the next yellow buoy it finds, or None."""
        self.sensors.sonar = self.sensors.camera = True
        truth = self.scenario.gate.buoys
        if self.yellow_buoys >= len(truth) or not self._detected():
            return None
        buoy = Buoy("yellow", self._measure(truth[self.yellow_buoys]), image=True)
        self.buoys.append(buoy)
        if self.yellow_buoys == 2:
            left, right = (b.position for b in self.buoys if b.colour == "yellow")
            self.gate = Gate(left, right)
        return buoy

    def plan_crossing_path(self, margin: float = 3.0) -> list[Vector] | None:
        """Approach, centre and exit points across the gate, ``margin`` metres either side; None without gate."""
        if self.gate is None:
            return None
        centre = self.gate.centre
        # Cross perpendicular to the line between the buoys, from the side the vehicle is on.
        dn, de = self.gate.right[0] - self.gate.left[0], self.gate.right[1] - self.gate.left[1]
        norm = math.hypot(dn, de) or 1.0
        pn, pe = -de / norm, dn / norm
        side = (self.position[0] - centre[0]) * pn + (self.position[1] - centre[1]) * pe
        sign = 1.0 if side >= 0 else -1.0
        before = (round(centre[0] + sign * pn * margin, 1), round(centre[1] + sign * pe * margin, 1), centre[2])
        after = (round(centre[0] - sign * pn * margin, 1), round(centre[1] - sign * pe * margin, 1), centre[2])
        self.path = [before, centre, after]
        return self.path

    # ------------------------------------------------------------------ TBM-1: buoy area

    def survey_area(self) -> list[Vector]:
        """A sonar survey of the buoy area: the interesting points (potential buoys) it detects."""
        self.sensors.sonar = True
        self.interesting_points = [self._measure(o.position) for o in self.scenario.buoy_area.objects]
        return list(self.interesting_points)

    def verify_point(self, point: Vector) -> Buoy | None:
        """Go to an interesting point and look with the camera: the buoy there, or None when it is none."""
        self.sensors.camera = True
        self.position = point
        truth = min(self.scenario.buoy_area.objects, key=lambda o: _distance(o.position, point))
        if truth.colour is None:
            return None
        buoy = Buoy(truth.colour, point, image=True)
        self.buoys.append(buoy)
        return buoy

    def finish_mapping(self) -> None:
        """The interesting points are verified: they are buoys on the map now, no longer potential ones."""
        self.interesting_points = []

    # ------------------------------------------------------------------ TBM-2: pipelines

    def given_pipeline_id(self) -> int | None:
        """The ID of the pipeline to inspect when the operation names none."""
        return self.scenario.pipelines.given_id

    def search_pipelines(self) -> list[Pipeline]:
        """Survey for pipeline structures and read their console markers; every structure detected."""
        self.sensors.sonar = self.sensors.camera = True
        found: list[Pipeline] = []
        for truth in self.scenario.pipelines.structures:
            known = next((p for p in self.pipelines if p.console_marker == truth.id), None)
            if known is None and self._detected():
                known = Pipeline(truth.id, self._measure(truth.position))
                self.pipelines.append(known)
            if known is not None:
                found.append(known)
        return found

    def select_pipeline(self, pipeline: Pipeline) -> None:
        """Take ``pipeline`` as the structure to work on and move in front of its console."""
        self.target_pipeline = pipeline
        self.position = pipeline.position

    def _truth_of(self, pipeline: Pipeline) -> PipelineSettings:
        return next(s for s in self.scenario.pipelines.structures if s.id == pipeline.console_marker)

    def inspect_pipe(self, pipe: Pipe) -> Damage | None:
        """Look along one yellow pipe of the target pipeline for the red damage marker."""
        assert self.target_pipeline is not None, "inspect_pipe needs a target pipeline"
        truth = self._truth_of(self.target_pipeline)
        pipe.inspected = True
        pipe.damage = (truth.left if pipe.side == "left" else truth.right).damage
        return pipe.damage

    @property
    def damaged_pipe(self) -> Pipe | None:
        """The damaged pipe of the target pipeline, once found."""
        return self.target_pipeline.damaged_pipe if self.target_pipeline is not None else None

    def turn_valve(self) -> bool:
        """Grab and turn the valve of the damaged pipe; False when it is stuck."""
        assert self.target_pipeline is not None, "turn_valve needs a target pipeline"
        if self._truth_of(self.target_pipeline).valve_stuck:
            return False
        self.valve_closed = True
        return True

    def touch_ring(self) -> None:
        """Get in contact with the ring."""
        if self.ring == "untouched":
            self.ring = "touched"

    def pull_ring(self) -> bool:
        """Remove the ring from its housing; False when it is stuck."""
        assert self.target_pipeline is not None, "pull_ring needs a target pipeline"
        if self._truth_of(self.target_pipeline).ring_stuck:
            return False
        self.ring = "grabbed"
        self.ring_on_board = True
        return True

    # ------------------------------------------------------------------ TBM-2: main pipe

    def search_main_pipe(self) -> MainPipe | None:
        """Survey for the main pipe; its near end when found."""
        truth = self.scenario.main_pipe
        if truth is None:
            return None
        if self.main_pipe is None:
            if not self._detected():
                return None
            self.main_pipe = MainPipe(self._measure(truth.start))
        self.position = self.main_pipe.end
        return self.main_pipe

    def main_pipe_length(self) -> float:
        """Length of the main pipe, m (0 when there is none)."""
        truth = self.scenario.main_pipe
        return _distance(truth.start, truth.end) if truth is not None else 0.0

    def follow_main_pipe(self) -> list[Marker]:
        """Follow the main pipe to its other end, reading the markers along it."""
        truth = self.scenario.main_pipe
        assert truth is not None and self.main_pipe is not None, "follow_main_pipe needs the main pipe"
        self.sensors.camera = True
        self.main_pipe.followed = True
        self.main_pipe.markers = sorted(truth.markers, key=lambda m: m.at)
        self.position = truth.end
        return list(self.main_pipe.markers)

    # ------------------------------------------------------------------ surface

    @property
    def depth(self) -> float:
        """Current depth, m."""
        return self.position[2]

    def ascend(self, metres: float) -> float:
        """Rise by up to ``metres``; the depth left."""
        n, e, d = self.position
        self.position = (n, e, max(0.0, d - metres))
        return self.position[2]

    # ------------------------------------------------------------------ memory

    def memory_view(self) -> dict[str, Any]:
        """The knowledge as the PoC memory fields mean it (thesis 5.1.2).

        The valve and the ring count only while the damaged pipe is known: the vehicle knows what it did to
        the damaged pipe's valve and ring, and forgets it with the pipe (the memory constraints say so).
        """
        damaged = self.damaged_pipe is not None
        return {
            "target_acquired": self.target_acquired,
            "yellow_buoys": self.yellow_buoys,
            "potential_buoys": bool(self.interesting_points),
            "pipeline_found": self.target_pipeline is not None,
            "damaged_pipe_found": damaged,
            "valve_closed": self.valve_closed and damaged,
            "ring": self.ring if damaged else "untouched",
            "main_pipe_found": self.main_pipe is not None,
            "main_pipe_markers_found": bool(self.main_pipe and self.main_pipe.markers),
        }

    def adopt_memory(self, memory: Mapping[str, Any]) -> None:
        """Bring the knowledge into line with the memory when they disagree (the executor's world hook).

        The executor calls this before every task. After a task they agree and nothing happens; they
        disagree when the memory was restored from a saved session or set by hand, and then the knowledge
        is rebuilt from it (``assume``).
        """
        view = self.memory_view()
        if any(name in memory and memory[name] != value for name, value in view.items()):
            self.assume({name: memory[name] for name in view if name in memory})

    def clear_knowledge(self) -> None:
        """Forget what was learned; what the vehicle changed in the world (valve, ring) stays changed."""
        self.waypoints, self.path, self.buoys, self.pipelines = [], [], [], []
        self.gate = self.target_pipeline = self.main_pipe = None
        self.interesting_points = []
        self.sensors = Sensors()
        self.messages_lost = 0

    def assume(self, memory: Mapping[str, Any]) -> None:
        """Make the knowledge agree with a memory state, e.g. the initial memory of a scripted session.

        Each true fact is learned from the scenario without noise or misses; false facts are forgotten.

        Raises:
            ScenarioError: a fact the scenario cannot support (a found pipeline where there is none).
        """
        self.clear_knowledge()
        values = {**self.memory_view(), **memory}
        if values["target_acquired"]:
            if self.scenario.receiver.waypoint is None:
                raise ScenarioError("memory says target acquired, but the scenario sends no waypoint")
            self.waypoints = [self.scenario.receiver.waypoint]
        truth = self.scenario.gate.buoys
        if values["yellow_buoys"] > len(truth):
            msg = f"memory says {values['yellow_buoys']} yellow buoys, the scenario has {len(truth)}"
            raise ScenarioError(msg)
        self.buoys = [Buoy("yellow", p, image=True) for p in truth[: values["yellow_buoys"]]]
        if values["yellow_buoys"] == 2:
            self.gate = Gate(truth[0], truth[1])
        if values["potential_buoys"]:
            if not self.scenario.buoy_area.objects:
                raise ScenarioError("memory says potential buoys, but the scenario's buoy area is empty")
            self.interesting_points = [o.position for o in self.scenario.buoy_area.objects]
        self._assume_pipeline(values)
        if values["main_pipe_found"]:
            if self.scenario.main_pipe is None:
                raise ScenarioError("memory says main pipe found, but the scenario has none")
            self.main_pipe = MainPipe(self.scenario.main_pipe.start)
            if values["main_pipe_markers_found"]:
                self.main_pipe.followed = True
                self.main_pipe.markers = list(self.scenario.main_pipe.markers)

    def _assume_pipeline(self, values: Mapping[str, Any]) -> None:
        self.valve_closed = bool(values["valve_closed"])
        self.ring = values["ring"]
        self.ring_on_board = self.ring == "grabbed"
        if not values["pipeline_found"]:
            return
        given = self.given_pipeline_id()
        truth = next((s for s in self.scenario.pipelines.structures if s.id == given), None)
        if truth is None:
            raise ScenarioError(f"memory says pipeline found, but the scenario has no pipeline ID {given}")
        pipeline = Pipeline(truth.id, truth.position)
        self.pipelines = [pipeline]
        self.target_pipeline = pipeline
        if values["damaged_pipe_found"]:
            for pipe in pipeline.pipes:
                pipe.inspected = True
                pipe.damage = (truth.left if pipe.side == "left" else truth.right).damage
            if pipeline.damaged_pipe is None:
                raise ScenarioError(f"memory says damaged pipe found, but pipeline {truth.id} has no damage")


def make_world(scenario: Path | None = None, seed: int = 0) -> World:
    """A fresh World over a scenario file (the bundled ``default.yaml`` when None)."""
    return World(load_scenario(scenario if scenario is not None else scenario_path("default")), seed=seed)


def describe(position: Vector) -> str:
    """A position in words: ``N 20.0 m, E 5.0 m, depth 3.0 m``."""
    return f"N {position[0]:.1f} m, E {position[1]:.1f} m, depth {position[2]:.1f} m"


def path_length(start: Vector, path: list[Vector]) -> float:
    """Length of the polyline from ``start`` through ``path``."""
    total, here = 0.0, start
    for point in path:
        total += _distance(here, point)
        here = point
    return total


def _distance(a: Vector, b: Vector) -> float:
    return math.dist(a, b)


def _midpoint(a: Vector, b: Vector) -> Vector:
    return (round((a[0] + b[0]) / 2, 1), round((a[1] + b[1]) / 2, 1), round((a[2] + b[2]) / 2, 1))


__all__ = [
    "SCENARIOS",
    "Buoy",
    "Gate",
    "MainPipe",
    "Pipe",
    "Pipeline",
    "Scenario",
    "ScenarioError",
    "Sensors",
    "Vector",
    "World",
    "describe",
    "load_scenario",
    "make_world",
    "path_length",
    "scenario_path",
]
