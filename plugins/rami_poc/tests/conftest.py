"""Fixtures of the rami_poc tests: real trees from the bundled spec, ticking on a real World."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import pytest
from rami_poc.world import World, scenario_path

from mmframework.bt.executor import Executor, TaskResult
from mmframework.bt.task_events import LOG_TOPIC
from mmframework.memory import MissionMemory
from mmframework.plugins import PluginHost
from mmframework.spec.models import VehicleSpec


@dataclass
class Mission:
    """An executor over the bundled rami_poc spec and a World made by the plugin's make_world hook."""

    spec: VehicleSpec
    world: World
    memory: MissionMemory
    executor: Executor

    def run(self, tag: str, params: Mapping[str, Any] | None = None, **kwargs: Any) -> TaskResult:
        return self.executor.run_task(tag, params, **kwargs)

    def run_all(self, *tags: str) -> list[TaskResult]:
        """Run tags in order; every one must succeed."""
        results = [self.run(tag) for tag in tags]
        failed = [(r.tag, r.reason) for r in results if r.status != "SUCCESS"]
        assert not failed, failed
        return results


def lines(result: TaskResult) -> list[str]:
    """The behaviour log lines of a task, in order."""
    return [e.text for e in result.events if e.topic == LOG_TOPIC]


@pytest.fixture
def mission(plugin_host: PluginHost) -> Callable[..., Mission]:
    """``mission(scenario="default", seed=0, memory=None)``: a fresh mission on a bundled scenario."""

    def _mission(
        scenario: str = "default",
        seed: int = 0,
        memory: Mapping[str, Any] | None = None,
        spec: VehicleSpec | None = None,
    ) -> Mission:
        spec = spec or plugin_host.load_vehicle("rami_poc")
        world = plugin_host.vehicle_for(spec).make_world(scenario_path(scenario), seed)
        assert isinstance(world, World)
        mem = MissionMemory(spec, memory)
        return Mission(spec, world, mem, Executor(plugin_host.vehicle_for(spec), world, mem))

    return _mission
