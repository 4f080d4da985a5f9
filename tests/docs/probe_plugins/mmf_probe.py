"""A local plugin implementing every hook of mmframework; each implementation records that it was called.

Loaded through ``--plugins-dir`` by tests/docs/test_hooks_exercised.py, so every run gets a fresh module.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from py_trees.common import Status

import mmframework
from mmframework.bt.context import LeafContext
from mmframework.bt.leaves import Step
from mmframework.hookspecs import RegisterBackend, RegisterBehaviour, RegisterParaphraser, RegisterVehicle
from mmframework.testing.lookup import LookupBackend

SPEC = Path(__file__).resolve().parents[1] / "probe_vehicle.yaml"
CALLS: dict[str, list[Any]] = {}


def record(hook: str, *args: Any) -> None:
    CALLS.setdefault(hook, []).append(args)


class ProbeWorld:
    def __init__(self) -> None:
        self.pings = 0


class Ping(Step):
    """``probe.ping``: count a ping on the world and set ``pinged``."""

    writes = ("pinged",)

    def __init__(self, name: str, context: LeafContext) -> None:
        super().__init__(name, context, ticks=1)

    def finish(self) -> Status:
        self.context.world.pings += 1
        self.memory.pinged = True
        self.log("Ping answered.")
        return Status.SUCCESS


class ProbeBackend(LookupBackend):
    name = "probe-lookup"

    def train(self, *args: Any, **kwargs: Any) -> Any:
        record("backend.train")
        return super().train(*args, **kwargs)


class EchoParaphraser:
    def __init__(self, spec: Any, planner: Any) -> None:
        record("paraphraser.made", spec.vehicle.name)

    def paraphrase(self, command: str, n: int, *, temperature: float, seed: int) -> list[str]:
        return [command] * n


@mmframework.hookimpl
def mmf_register_vehicles(register: RegisterVehicle) -> None:
    record("register_vehicles")
    register("probe_vehicle", SPEC)


@mmframework.hookimpl
def mmf_register_behaviours(register: RegisterBehaviour) -> None:
    record("register_behaviours")
    register("probe.ping", Ping)


@mmframework.hookimpl
def mmf_register_model_backends(register: RegisterBackend) -> None:
    record("register_model_backends")
    register("probe-lookup", ProbeBackend)


@mmframework.hookimpl
def mmf_register_paraphrasers(register: RegisterParaphraser) -> None:
    record("register_paraphrasers")
    register("probe-echo", EchoParaphraser)


@mmframework.hookimpl
def mmf_render_memory_context(spec: Any, memory: Any, command: str) -> list[str] | None:
    record("render_memory_context", command)
    return ["The probe says hello"] if "hello" in command else None


@mmframework.hookimpl
def mmf_extra_operations(spec: Any) -> list[Any] | None:
    from mmframework.spec.models import Operation

    record("extra_operations")
    return [Operation(tag="probe extra", description="an operation only the plugin knows")]


@mmframework.hookimpl
def mmf_build_extra_examples(spec: Any, seed: int) -> list[dict[str, Any]] | None:
    record("build_extra_examples", seed)
    return [{"command": "ping twice", "expected": ["ping", "ping"], "memory": {}}]


@mmframework.hookimpl
def mmf_make_world(spec: Any, scenario: Path | None, seed: int) -> Any:
    record("make_world", scenario, seed)
    return ProbeWorld() if spec.vehicle.name == "probe_vehicle" else None


@mmframework.hookimpl
def mmf_describe_scene(spec: Any, world: Any) -> Any:
    from mmframework.scene import Marker, Scene

    record("describe_scene", spec.vehicle.name)
    if spec.vehicle.name != "probe_vehicle":
        return None
    return Scene(title=f"{world.pings} pings", shapes=[Marker(at=(float(world.pings), 0.0), label="probe")])


@mmframework.hookimpl
def mmf_ingest_logs(path: Path, vehicle: str | None) -> Any:
    from mmframework.logs.mission_events import IngestResult

    record("ingest_logs", path, vehicle)
    return IngestResult(path=str(path), format="ros1", notes=("read by the probe plugin",))


@mmframework.hookimpl
def mmf_observe_manager_event(event: Any) -> None:
    record("observe_manager_event", event.kind)


@mmframework.hookimpl
def mmf_run_experiment(vehicle: str, out: Path, quick: bool, sessions: int | None, adapter: Path | None) -> Path | None:
    record("run_experiment", vehicle, quick, sessions, adapter)
    report = out / "probe-report.md"
    report.write_text("# probe experiment\n", encoding="utf-8")
    return report
