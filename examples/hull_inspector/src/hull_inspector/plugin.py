"""Hook implementations of the hull_inspector vehicle plugin."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import mmframework
from mmframework.hookspecs import RegisterBehaviour, RegisterVehicle

if TYPE_CHECKING:
    from mmframework.scene import Scene
    from mmframework.spec.models import VehicleSpec

    from .world import HullWorld

VEHICLE = "hull_inspector"


@mmframework.hookimpl
def register_vehicles(register: RegisterVehicle) -> None:
    register(VEHICLE, Path(__file__).with_name("vehicle.yaml"))


@mmframework.hookimpl
def register_behaviours(register: RegisterBehaviour) -> None:
    from .behaviours import register as register_hull

    register_hull(register)


@mmframework.hookimpl
def make_world(spec: VehicleSpec, scenario: Path | None, seed: int) -> HullWorld | None:
    if spec.vehicle.name != VEHICLE:
        return None  # another vehicle's world: let its plugin answer
    from .world import make_world as make_hull_world

    return make_hull_world(scenario, seed=seed)


@mmframework.hookimpl
def describe_scene(spec: VehicleSpec, world: object) -> Scene | None:
    from .world import HullWorld

    if spec.vehicle.name != VEHICLE or not isinstance(world, HullWorld):
        return None  # another vehicle's world
    from .scene import hull_scene

    return hull_scene(world)
