"""Hook implementations of the zeno_ros vehicle plugin.

Heavy modules (the simulator, py_trees leaves, rosbags) are imported inside the hooks, so loading the
plugin for ``mmf --help`` stays cheap.
"""

from __future__ import annotations

from importlib.resources import as_file, files
from pathlib import Path
from typing import TYPE_CHECKING

import mmframework
from mmframework.hookspecs import RegisterBehaviour, RegisterVehicle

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


def spec_path() -> Path:
    """The bundled vehicle spec (package data)."""
    with as_file(files("zeno_ros") / "vehicle.yaml") as path:
        return Path(path)


@mmframework.hookimpl
def register_vehicles(register: RegisterVehicle) -> None:
    register(VEHICLE, spec_path())


@mmframework.hookimpl
def register_behaviours(register: RegisterBehaviour) -> None:
    from .behaviours import register_zeno_behaviours

    register_zeno_behaviours(register)


@mmframework.hookimpl
def make_world(spec: VehicleSpec, scenario: Path | None, seed: int) -> ZenoWorld | None:
    if spec.vehicle.name != VEHICLE:
        return None
    from .world import make_zeno_world

    return make_zeno_world(scenario, seed=seed)


@mmframework.hookimpl
def describe_scene(spec: VehicleSpec, world: object) -> Scene | None:
    from .world import ZenoWorld

    if spec.vehicle.name != VEHICLE or not isinstance(world, ZenoWorld):
        return None
    from .scene import zeno_scene

    return zeno_scene(world)


@mmframework.hookimpl
def extra_operations(spec: VehicleSpec) -> list[Operation] | None:
    if spec.vehicle.name != VEHICLE:
        return None
    from .missions import MissionsFile, default_missions_path, missions_operations

    path = default_missions_path()
    watched = _missions_files.setdefault(path, MissionsFile(path))
    return missions_operations(watched.reload(), known_subtrees=set(spec.behavior_trees))


@mmframework.hookimpl
def ingest_logs(path: Path, vehicle: str | None) -> IngestResult | None:
    if vehicle != VEHICLE:
        return None
    from .logs import ingest_zeno_bag

    return ingest_zeno_bag(path)


@mmframework.hookimpl
def run_experiment(vehicle: str, out: Path, quick: bool, sessions: int | None, adapter: Path | None) -> Path | None:
    if vehicle != VEHICLE:
        return None
    from mmframework.plugins import make_host

    from .experiment.harness import run_experiment as run

    return run(make_host(), out, quick=quick, sessions_per_set=sessions, adapter=adapter)
