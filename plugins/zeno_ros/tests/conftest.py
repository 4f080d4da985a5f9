"""Fixtures: a fresh host per test, the zeno spec with its missions-file operations, worlds and executors."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

import pytest
from zeno_ros.missions import MISSIONS_ENV, MissionsFile, default_missions_path, missions_operations
from zeno_ros.sim.scenario import load_scenario
from zeno_ros.world import ZenoWorld

from mmframework.bt.executor import Executor
from mmframework.memory import MissionMemory
from mmframework.plugins import PluginHost
from mmframework.spec.models import VehicleSpec


@pytest.fixture(autouse=True)
def _bundled_missions(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests never pick up a developer's $MMF_ZENO_MISSIONS."""
    monkeypatch.delenv(MISSIONS_ENV, raising=False)


@pytest.fixture
def spec(plugin_host: PluginHost) -> VehicleSpec:
    """The zeno_ros spec as loaded from the plugin."""
    return plugin_host.load_vehicle("zeno_ros")


@pytest.fixture
def missions_path(tmp_path: Path) -> Path:
    """An editable copy of the bundled missions file."""
    target = tmp_path / "missions.yaml"
    shutil.copy(default_missions_path(), target)
    return target


def run_spec_for(spec: VehicleSpec, missions: MissionsFile) -> VehicleSpec:
    """``spec`` with the missions file's tags as operations, as ``mmf send`` builds it."""
    ops = missions_operations(missions.reload(), set(spec.behavior_trees))
    return spec.model_copy(update={"operations": [*spec.operations, *ops]})


WorldFactory = Callable[..., tuple[ZenoWorld, Executor]]


@pytest.fixture
def make_world(plugin_host: PluginHost, spec: VehicleSpec, missions_path: Path) -> WorldFactory:
    """``make_world(scenario=None, seed=0)`` -> a world on the tmp missions copy and an executor over it."""

    def factory(scenario: Path | None = None, seed: int = 0) -> tuple[ZenoWorld, Executor]:
        missions = MissionsFile(missions_path)
        world = ZenoWorld(load_scenario(scenario, seed=seed), missions)
        run_spec = run_spec_for(spec, missions)
        return world, Executor(plugin_host.vehicle_for(run_spec), world=world, memory=MissionMemory(run_spec))

    return factory


def texts(result: object) -> list[str]:
    """The behaviour log lines of a task result."""
    events = getattr(result, "events", ())
    return [e.text for e in events if e.topic == "/rosout"]
