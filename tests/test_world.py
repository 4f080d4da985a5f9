"""The World protocols (``mmframework.world``): a world lacking an optional part gets the neutral behaviour, a
world with it gets it used. The worlds are the bundled vehicles' own (RAMI's has few parts, Zeno's many),
run by the real executor and the mission loop."""

from __future__ import annotations

from typing import Any

import pytest

from mmframework import world as worlds
from mmframework.bt.executor import Executor
from mmframework.errors import MmfError
from mmframework.manager.mission_loop import MissionRuntime, QueueObserver, rule_based_runtime
from mmframework.memory import MissionMemory
from mmframework.plugins import PluginHost
from mmframework.spec.models import VehicleSpec


@pytest.fixture
def rami(plugin_host: PluginHost) -> tuple[VehicleSpec, worlds.World]:
    spec = plugin_host.load_vehicle("rami_poc")
    world = plugin_host.vehicle_for(spec).make_world(None, 0)
    assert world is not None
    return spec, world


@pytest.fixture
def zeno(plugin_host: PluginHost, monkeypatch: pytest.MonkeyPatch) -> tuple[VehicleSpec, worlds.World]:
    monkeypatch.delenv("MMF_ZENO_MISSIONS", raising=False)
    spec = plugin_host.load_vehicle("zeno_ros")
    world = plugin_host.vehicle_for(spec).make_world(None, 0)
    assert world is not None
    return spec, world


OPTIONAL = (
    worlds.ExpandsAliases,
    worlds.HasStopMessages,
    worlds.Stoppable,
    worlds.RequestsStops,
    worlds.NumbersQueues,
    worlds.ReportsConfigProblem,
    worlds.Snapshots,
    worlds.PacedRealtime,
    worlds.RecordsBags,
    worlds.Plottable,
)


def test_each_bundled_world_has_the_parts_it_implements(
    rami: tuple[VehicleSpec, worlds.World], zeno: tuple[VehicleSpec, worlds.World]
) -> None:
    _, rami_world = rami
    _, zeno_world = zeno
    assert isinstance(rami_world, worlds.World) and isinstance(zeno_world, worlds.World)
    assert [p.__name__ for p in OPTIONAL if isinstance(rami_world, p)] == []
    assert isinstance(rami_world, worlds.HasClock) and isinstance(rami_world, worlds.AdoptsMemory)
    assert all(isinstance(zeno_world, p) for p in (*OPTIONAL, worlds.HasClock, worlds.AdoptsMemory))


def test_a_world_without_the_optional_parts_gets_the_neutral_behaviour(rami: tuple[VehicleSpec, worlds.World]) -> None:
    _, world = rami
    assert worlds.expand(world, ["survey", "map area"]) == ["survey", "map area"]
    assert worlds.is_stop(world, "stop") is False
    assert worlds.stop(world, "operator") is False
    assert worlds.config_problem(world) is None
    assert worlds.snapshot(world) is None
    worlds.new_queue(world)  # nothing to number: no error
    assert worlds.expand(None, ["a"]) == ["a"] and not worlds.is_stop(None, "a")


def test_a_world_with_the_optional_parts_gets_them_used(zeno: tuple[VehicleSpec, worlds.World]) -> None:
    _, world = zeno
    assert worlds.expand(world, ["make move A"]) == ["make move black A", "make move red A", "make move white A"]
    assert worlds.is_stop(world, "stop_mission") and not worlds.is_stop(world, "central survey")
    assert worlds.stop(world, "nothing runs") is False  # it stopped the guidance; no mission was aborted
    assert worlds.config_problem(world) is None
    saved = worlds.snapshot(world)
    assert saved is not None and saved["pose"] and saved["found"] == []


def test_a_misspelt_capability_is_not_one() -> None:
    class Sloppy:
        def expands(self, tags: list[str]) -> list[str]:  # not ``expand``
            return ["never used"]

        def is_stop(self, tag: str) -> bool:
            return tag == "halt"

    assert not isinstance(Sloppy(), worlds.ExpandsAliases)
    assert worlds.expand(Sloppy(), ["a"]) == ["a"]
    assert worlds.is_stop(Sloppy(), "halt")  # the part it has is used


def test_the_executor_takes_the_world_clock_and_gives_the_world_the_memory(
    plugin_host: PluginHost, rami: tuple[VehicleSpec, worlds.World]
) -> None:
    spec, world = rami
    assert isinstance(world, worlds.HasClock)
    memory = MissionMemory(spec)
    executor = Executor(plugin_host.vehicle_for(spec), world, memory)
    assert executor.clock is world.clock
    memory.update({"yellow_buoys": 2})
    executor.run_task("survey")
    assert world.memory_view()["yellow_buoys"] == 2  # type: ignore[attr-defined]
    bare = Executor(plugin_host.vehicle_for(spec), None, MissionMemory(spec))
    assert bare.clock is not world.clock


# --------------------------------------------------------------------------- the loop on a plain world


class Told(QueueObserver):
    def __init__(self) -> None:
        self.lines: list[str] = []

    def task_start(self, tag: str) -> None:
        self.lines.append(f"start {tag}")

    def nothing_to_run(self, tag: str, description: str) -> None:
        self.lines.append(f"idle {tag}")

    def task_result(self, result: Any) -> None:
        self.lines.append(f"{result.tag} {result.status}")


def test_the_rule_based_loop_runs_rami_with_neutral_world_parts(
    plugin_host: PluginHost, rami: tuple[VehicleSpec, worlds.World]
) -> None:
    spec, world = rami
    runtime = rule_based_runtime(plugin_host.vehicle_for(spec), world)
    told = Told()
    queue = runtime.queue_for(["acquire target", "skip", "move to waypoint"], told)
    results = runtime.run_queue(queue, told)
    assert told.lines == [
        "start acquire target",
        "acquire target SUCCESS",
        "start skip",
        "idle skip",  # no subtree: nothing runs
        "start move to waypoint",
        "move to waypoint SUCCESS",
    ]
    assert [r.tag for r in results] == ["acquire target", "move to waypoint"]
    with pytest.raises(MmfError, match=r"unknown mission 'dance' \(known: acquire target, move to waypoint, "):
        runtime.queue_for(["dance"], told)


def test_without_a_completed_field_the_memory_keeps_no_list(
    plugin_host: PluginHost, rami: tuple[VehicleSpec, worlds.World]
) -> None:
    spec, world = rami
    assert spec.manager.completed_field is None
    memory = MissionMemory(spec)
    before = memory.as_dict()
    runtime = MissionRuntime(Executor(plugin_host.vehicle_for(spec), world, memory), completed_field=None)
    assert runtime.run_task("acquire target").succeeded
    assert set(memory.as_dict()) == set(before)
