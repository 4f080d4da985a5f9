"""Hook implementations of the hull_inspector vehicle plugin.

The host calls the per-vehicle hooks for this plugin's vehicle only, so they never check a vehicle's name.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import mmframework
from mmframework.registration import vehicle_plugin

if TYPE_CHECKING:
    from mmframework.scene import Scene
    from mmframework.spec.models import VehicleSpec

    from .world import HullWorld

VEHICLE = "hull_inspector"


mmf_register_vehicles, mmf_register_behaviours = vehicle_plugin(
    VEHICLE, package="hull_inspector", behaviours="hull_inspector.behaviours:register"
)


@mmframework.hookimpl
def mmf_make_world(spec: VehicleSpec, scenario: Path | None, seed: int) -> HullWorld | None:
    from .world import make_world as make_hull_world

    return make_hull_world(scenario, seed=seed)


@mmframework.hookimpl
def mmf_describe_scene(spec: VehicleSpec, world: object) -> Scene | None:
    from .world import HullWorld

    if not isinstance(world, HullWorld):
        return None  # a world of another type: nothing to draw
    from .scene import hull_scene

    return hull_scene(world)
