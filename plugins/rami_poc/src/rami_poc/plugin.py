"""Hook implementations of the rami_poc vehicle plugin."""

from __future__ import annotations

from importlib.resources import as_file, files
from pathlib import Path
from typing import TYPE_CHECKING

import mmframework
from mmframework.hookspecs import RegisterBehaviour, RegisterVehicle

if TYPE_CHECKING:
    from mmframework.scene import Scene
    from mmframework.spec.models import VehicleSpec

    from .world import World

VEHICLE = "rami_poc"


def spec_path() -> Path:
    """The bundled vehicle spec (package data)."""
    with as_file(files("rami_poc") / "vehicle.yaml") as path:
        return Path(path)


@mmframework.hookimpl
def register_vehicles(register: RegisterVehicle) -> None:
    register(VEHICLE, spec_path())


@mmframework.hookimpl
def register_behaviours(register: RegisterBehaviour) -> None:
    from .behaviours import register as register_rami

    register_rami(register)


@mmframework.hookimpl
def make_world(spec: VehicleSpec, scenario: Path | None, seed: int) -> World | None:
    if spec.vehicle.name != VEHICLE:
        return None
    from .world import make_world as make_rami_world

    return make_rami_world(scenario, seed=seed)


@mmframework.hookimpl
def describe_scene(spec: VehicleSpec, world: object) -> Scene | None:
    from .world import World

    if spec.vehicle.name != VEHICLE or not isinstance(world, World):
        return None
    from .scene import rami_scene

    return rami_scene(world)
