"""Fixtures of the dataset tests: the RAMI PoC spec and its dataset (built once), and a toy spec."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from mmframework.dataset import Dataset, build_dataset
from mmframework.plugins import make_host
from mmframework.spec import VehicleSpec, load_spec

TOY: dict[str, Any] = {
    "vehicle": {"name": "toy", "description": "A toy vehicle for dataset tests."},
    "operations": [
        {"tag": "find buoy", "description": "finds a buoy"},
        {"tag": "pass gate", "description": "crosses the gate"},
        {"tag": "surface", "description": "goes up"},
        {"tag": "skip", "description": "does nothing"},
    ],
    "memory": [
        {
            "name": "buoys",
            "type": "int",
            "default": 0,
            "minimum": 0,
            "maximum": 2,
            "render": "{{ value }} of 2 buoys found",
        },
        {"name": "lights", "type": "bool", "default": False, "render": "Lights {{ 'on' if value else 'off' }}"},
    ],
    "keyword_filters": {"fields": {"buoys": ["gate", "buoy"], "lights": ["light", "lights"]}},
    "dataset": {
        "examples_per_batch": 20,
        "self_reflection_per_batch": 5,
        "constraints": ["buoys < 2 or lights"],
        "requests": {
            "gate": {
                "train": ["cross the gate", "go through the gate", "pass the gate"],
                "test": ["the gate, get across it somehow"],
            },
            "up": {"train": ["surface", "go up"], "test": ["head for the sky"]},
        },
        "plans": [
            {"id": "gate_find", "request": "gate", "plan": ["find buoy", "pass gate"], "memory": [{"buoys": [0, 1]}]},
            {"id": "gate_pass", "request": "gate", "plan": ["pass gate"], "memory": [{"buoys": 2}]},
            {"id": "up", "request": "up", "plan": ["surface"], "examples": 10},
        ],
    },
}


def write_spec(folder: Path, name: str = "toy.yaml", **dataset: Any) -> Path:
    """Write the toy spec with ``dataset`` keys replaced, and return its path."""
    data = {**TOY, "dataset": {**TOY["dataset"], **dataset}}
    path = folder / name
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


@pytest.fixture
def toy_spec(tmp_path: Path) -> VehicleSpec:
    """The toy spec, loaded from a file."""
    return load_spec(write_spec(tmp_path))


@pytest.fixture(scope="session")
def rami_spec() -> VehicleSpec:
    """The bundled RAMI PoC spec (immutable, so shared)."""
    return make_host().load_vehicle("rami_poc")


@pytest.fixture(scope="session")
def rami_dataset(rami_spec: VehicleSpec) -> Dataset:
    """The RAMI PoC dataset with the spec's seed, built once for the session (records are immutable)."""
    return build_dataset(make_host().vehicle_for(rami_spec))
