"""A tiny vehicle spec for the prompt tests, written to a folder so template overrides resolve."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from mmframework.plugins import make_host
from mmframework.spec import VehicleSpec

TOY = {
    "vehicle": {"name": "toy", "description": "A toy vehicle for prompt tests."},
    "operations": [
        {"tag": "find buoy", "description": "finds a buoy"},
        {"tag": "pass gate", "description": "crosses the gate"},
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
        {
            "name": "target",
            "type": "bool",
            "default": False,
            "render": "Target {{ 'acquired' if value else 'not acquired' }}",
        },
    ],
    "keyword_filters": {"fields": {"buoys": ["gate", "buoy"], "target": ["target"]}},
    "dataset": {
        "requests": {"gate": {"train": ["cross the gate"], "test": ["go over the gate thing"]}},
        "plans": [{"id": "gate", "request": "gate", "plan": ["find buoy", "pass gate"]}],
    },
}


def write_spec(folder: Path, **sections: Any) -> VehicleSpec:
    """Write the toy spec, with ``sections`` replacing top-level keys, and load it as `mmf validate` does."""
    data = {**TOY, **sections}
    path = folder / "toy.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    # Through a host: its templates are rendered once at load (catalogue.checks), not by the spec loader.
    return make_host(entry_points=False).load_vehicle(str(path))


@pytest.fixture
def toy_spec(tmp_path: Path) -> VehicleSpec:
    """The toy spec, loaded from a file in ``tmp_path``."""
    return write_spec(tmp_path)
