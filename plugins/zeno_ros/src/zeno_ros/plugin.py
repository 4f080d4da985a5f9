"""Hook implementations of the zeno_ros vehicle plugin.

Heavy modules (the simulator, py_trees leaves, rosbags) are imported inside the hooks, so loading the
plugin for ``mmf --help`` stays cheap. The per-vehicle hooks are called for the zeno_ros vehicle only (the
host dispatches them to the plugin that registered the vehicle), so none of them looks at a vehicle's name.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import mmframework
from mmframework.registration import vehicle_plugin

if TYPE_CHECKING:
    from mmframework.logs.mission_events import IngestResult
    from mmframework.scene import Scene
    from mmframework.spec.models import Operation, VehicleSpec

    from .missions import MissionsFile
    from .world import ZenoWorld

VEHICLE = "zeno_ros"

# The last good missions file per path, so an invalid edit keeps the previous operations in force for
# extra_operations too (dispatch keeps its own in the world).
_missions_files: dict[Path, MissionsFile] = {}


mmf_register_vehicles, mmf_register_behaviours = vehicle_plugin(
    VEHICLE, package="zeno_ros", behaviours="zeno_ros.behaviours:register_zeno_behaviours"
)


@mmframework.hookimpl
def mmf_make_world(spec: VehicleSpec, scenario: Path | None, seed: int) -> ZenoWorld | None:
    from .world import make_zeno_world

    return make_zeno_world(scenario, seed=seed)


@mmframework.hookimpl
def mmf_describe_scene(spec: VehicleSpec, world: object) -> Scene | None:
    from .world import ZenoWorld

    if not isinstance(world, ZenoWorld):
        return None
    from .scene import zeno_scene

    return zeno_scene(world)


@mmframework.hookimpl
def mmf_extra_operations(spec: VehicleSpec) -> list[Operation] | None:
    from .missions import MissionsFile, default_missions_path, missions_operations

    path = default_missions_path()
    watched = _missions_files.setdefault(path, MissionsFile(path))
    return missions_operations(watched.reload(), known_subtrees=set(spec.behavior_trees))


@mmframework.hookimpl
def mmf_ingest_logs(path: Path, vehicle: str | None) -> IngestResult | None:
    from .logs import ingest_zeno_bag

    return ingest_zeno_bag(path)


@mmframework.hookimpl
def mmf_run_experiment(vehicle: str, out: Path, quick: bool, sessions: int | None, adapter: Path | None) -> Path | None:
    from mmframework.plugins import make_host

    from .experiment.harness import run_experiment as run

    return run(make_host(), out, quick=quick, sessions_per_set=sessions, adapter=adapter)
