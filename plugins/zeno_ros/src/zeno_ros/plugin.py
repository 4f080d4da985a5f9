"""Hook implementations of the zeno_ros vehicle plugin."""

from __future__ import annotations

from importlib.resources import as_file, files
from pathlib import Path

import mmframework
from mmframework.hookspecs import RegisterVehicle


def spec_path() -> Path:
    """The bundled vehicle spec (package data)."""
    with as_file(files("zeno_ros") / "vehicle.yaml") as path:
        return Path(path)


@mmframework.hookimpl
def register_vehicles(register: RegisterVehicle) -> None:
    register("zeno_ros", spec_path())
