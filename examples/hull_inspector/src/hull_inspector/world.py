"""A toy hull-inspection world: a hull with anomalies along it, a dock, and a battery that drains."""

from __future__ import annotations

import random
from collections.abc import Mapping
from dataclasses import dataclass, field
from importlib.resources import as_file, files
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from mmframework.errors import MmfError


class ScenarioError(MmfError):
    """A scenario file that is missing or does not fit the scenario model."""


class Anomaly(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    at: float = Field(ge=0, description="Distance from the bow, m.")
    kind: str = Field(description="What it is, e.g. 'corrosion patch'.")
    size_cm: float = Field(gt=0, description="Largest extent, cm.")


class Scenario(BaseModel):
    """The hull, its anomalies and the vehicle's battery; never changed by the mission."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    description: str = Field("", description="What this scenario shows.")
    hull_length: float = Field(60.0, gt=0, description="Hull length, m.")
    anomalies: list[Anomaly] = Field(default_factory=list, description="Anomalies on the hull.")
    detection_probability: float = Field(1.0, gt=0, le=1, description="Chance a transect sees an anomaly.")
    battery: float = Field(100.0, ge=0, le=100, description="Battery at mission start, percent.")
    drain_per_metre: float = Field(0.5, ge=0, description="Battery percent a transect uses per metre of hull.")


def load_scenario(path: Path | None) -> Scenario:
    """Read a scenario YAML (the bundled ``default.yaml`` when None)."""
    if path is None:
        with as_file(files("hull_inspector") / "scenarios" / "default.yaml") as bundled:
            path = Path(bundled)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
        return Scenario.model_validate(data)
    except FileNotFoundError:
        raise ScenarioError(f"{path}: scenario file not found") from None
    except (yaml.YAMLError, ValidationError) as exc:
        first = str(exc).splitlines()[:3]
        raise ScenarioError(f"{path}: invalid scenario: {' '.join(first)}") from None


@dataclass
class HullWorld:
    """The simulated vehicle beside the hull: behaviours call its methods; the framework only ``Snapshots`` it."""

    scenario: Scenario
    seed: int = 0
    docked: bool = True
    depth: float = 0.0
    battery: float = 100.0
    found: list[Anomaly] = field(default_factory=list)
    inspected: int = 0
    photos: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.battery = self.scenario.battery
        self._rng = random.Random(self.seed)

    @property
    def battery_level(self) -> str:
        """The battery as the memory field says it: high, medium or low."""
        return "high" if self.battery >= 60 else "medium" if self.battery >= 25 else "low"

    def _drain(self, percent: float) -> None:
        self.battery = max(0.0, self.battery - percent)

    def dive(self, depth: float) -> None:
        self.docked, self.depth = False, depth
        self._drain(3)

    def transect(self) -> list[Anomaly]:
        """Sweep the hull bow to stern; return the anomalies seen for the first time."""
        new = [
            a
            for a in self.scenario.anomalies
            if a not in self.found and self._rng.random() < self.scenario.detection_probability
        ]
        self.found += sorted(new, key=lambda a: a.at)
        self._drain(self.scenario.hull_length * self.scenario.drain_per_metre)
        return new

    def next_anomaly(self) -> Anomaly | None:
        """The first found anomaly not inspected yet."""
        return self.found[self.inspected] if self.inspected < len(self.found) else None

    def inspect(self) -> Anomaly:
        anomaly = self.found[self.inspected]
        self.inspected += 1
        self._drain(2)
        return anomaly

    def photograph(self) -> str:
        subject = f"anomaly {self.inspected}" if self.inspected else "hull"
        self.photos.append(f"photo {len(self.photos) + 1} ({subject})")
        self._drain(1)
        return self.photos[-1]

    def return_to_dock(self) -> None:
        self.docked, self.depth, self.battery = True, 0.0, 100.0  # the dock charges the battery

    def abort(self) -> None:
        self.depth = 0.0

    def snapshot(self) -> dict[str, Any]:
        """What the mission changed, as JSON (the manager saves it beside the memory)."""
        return {
            "docked": self.docked,
            "depth": self.depth,
            "battery": self.battery,
            "found": [a.model_dump() for a in self.found],
            "inspected": self.inspected,
            "photos": list(self.photos),
        }

    def restore(self, state: Mapping[str, Any]) -> None:
        """Take back a ``snapshot`` (``mmf run --resume``), so a resumed session inspects the anomalies found."""
        self.docked, self.depth, self.battery = bool(state["docked"]), float(state["depth"]), float(state["battery"])
        self.found = [Anomaly.model_validate(a) for a in state["found"]]
        self.inspected, self.photos = int(state["inspected"]), list(state["photos"])


def make_world(scenario: Path | None = None, seed: int = 0) -> HullWorld:
    """A fresh world over a scenario file."""
    return HullWorld(load_scenario(scenario), seed=seed)
