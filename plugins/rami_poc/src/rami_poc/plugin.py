"""Hook implementations of the rami_poc vehicle plugin.

The per-vehicle hooks are called for the rami_poc vehicle only (the host dispatches them to the plugin that
registered the vehicle), so none of them looks at the vehicle's name.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import mmframework
from mmframework.registration import vehicle_plugin

if TYPE_CHECKING:
    from mmframework.scene import Scene
    from mmframework.spec.models import VehicleSpec

    from .world import World

VEHICLE = "rami_poc"

mmf_register_vehicles, mmf_register_behaviours = vehicle_plugin(
    VEHICLE, package="rami_poc", behaviours="rami_poc.behaviours:register"
)


@mmframework.hookimpl
def mmf_make_world(spec: VehicleSpec, scenario: Path | None, seed: int) -> World | None:
    from .world import make_world as make_rami_world

    return make_rami_world(scenario, seed=seed)


@mmframework.hookimpl
def mmf_describe_scene(spec: VehicleSpec, world: object) -> Scene | None:
    from .world import World

    if not isinstance(world, World):
        return None
    from .scene import rami_scene

    return rami_scene(world)
