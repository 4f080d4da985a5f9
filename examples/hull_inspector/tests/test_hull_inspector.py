"""Tests of the hull_inspector plugin: the spec validates, every tree builds, and the world behaves."""

from __future__ import annotations

from pathlib import Path

import pytest

from mmframework.bt.executor import Executor, TaskResult
from mmframework.memory import MissionMemory
from mmframework.plugins import PluginHost, make_host

EXAMPLES = Path(__file__).resolve().parents[2]
SCENARIOS = EXAMPLES / "hull_inspector" / "src" / "hull_inspector" / "scenarios"


@pytest.fixture
def host() -> PluginHost:
    return make_host(EXAMPLES)


def run(host: PluginHost, tags: list[str], scenario: str = "default") -> tuple[Executor, list[TaskResult]]:
    spec = host.load_vehicle("hull_inspector")
    world = host.vehicle_for(spec).make_world(SCENARIOS / f"{scenario}.yaml", 0)
    executor = Executor(host.vehicle_for(spec), world, MissionMemory(spec))
    return executor, [executor.run_task(tag, {}) for tag in tags]


def test_spec_validates(host: PluginHost) -> None:
    spec = host.load_vehicle("hull_inspector")
    assert "skip" in spec.tags and spec.memory_field("docked").default is True


def test_a_full_inspection_writes_the_memory(host: PluginHost) -> None:
    tags = ["dive to depth", "transect hull", "inspect anomaly", "photograph", "return to dock"]
    executor, results = run(host, tags)
    assert [r.status for r in results] == ["SUCCESS"] * 5
    assert executor.memory.as_dict() == {"anomalies_found": 2, "battery": "high", "docked": True}


@pytest.mark.parametrize(
    ("tags", "scenario", "reason"),
    [
        (["transect hull"], "default", "vehicle is docked"),
        (["dive to depth", "inspect anomaly"], "default", "no anomaly left"),
        (["dive to depth", "transect hull", "transect hull"], "low_battery", "battery low"),
    ],
)
def test_failures_say_why(host: PluginHost, tags: list[str], scenario: str, reason: str) -> None:
    _, results = run(host, tags, scenario)
    assert [r.status for r in results] == ["SUCCESS"] * (len(tags) - 1) + ["FAILURE"]
    assert reason in results[-1].reason


def test_a_resumed_session_inspects_what_the_saved_one_found(host: PluginHost, tmp_path: Path) -> None:
    from mmframework.manager.session import open_manager
    from mmframework.planning import ModelPlanner
    from mmframework.testing.lookup import LookupPlanner

    spec = host.load_vehicle("hull_inspector")

    def manager(resume: bool):  # type: ignore[no-untyped-def]
        planner = ModelPlanner(host.vehicle_for(spec), LookupPlanner())  # no command is planned here
        return open_manager(host, "hull_inspector", session_dir=tmp_path, planner=planner, resume=resume)

    with manager(resume=False) as first:
        for tag in ("dive to depth", "transect hull"):
            assert first.executor.run_task(tag, {}).status == "SUCCESS"
        first.save_state()
        found = first.executor.world.snapshot()["found"]
    assert len(found) == 2
    with manager(resume=True) as resumed:  # a fresh world: docked, nothing found, unless restored
        world = resumed.executor.world
        assert world.snapshot()["found"] == found and not world.docked
        assert [resumed.executor.run_task("inspect anomaly", {}).status for _ in range(3)] == [
            "SUCCESS",
            "SUCCESS",
            "FAILURE",
        ]


def test_another_vehicles_world_is_not_made_here(host: PluginHost) -> None:
    # The host asks only a vehicle's own plugin for its world: this plugin never sees rami_poc's spec.
    from hull_inspector.world import HullWorld

    assert not isinstance(host.vehicle("rami_poc").make_world(None, 0), HullWorld)
    assert isinstance(host.vehicle("hull_inspector").make_world(None, 0), HullWorld)


def test_the_scene_shows_what_the_transect_found(host: PluginHost) -> None:
    from mmframework.scene import Marker

    spec = host.load_vehicle("hull_inspector")
    world = host.vehicle_for(spec).make_world(None, 0)
    before = host.vehicle_for(spec).describe_scene(world)
    world.dive(5.0)
    world.transect()
    after = host.vehicle_for(spec).describe_scene(world)
    assert before is not None and after is not None
    anomalies = [s for s in after.shapes if isinstance(s, Marker) and s.legend == "anomaly found"]
    assert len(anomalies) == len(world.found) > 0
    assert not [s for s in before.shapes if isinstance(s, Marker) and s.legend == "anomaly found"]
