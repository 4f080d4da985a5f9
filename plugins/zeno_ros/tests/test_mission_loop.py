"""The one mission loop (``mmframework.manager.mission_loop``) on Zeno: the real executor, trees and simulator.

Both managers run their tasks through it: the rule-based queue of `mmf send` (``run_queue``) and the SLM
manager (``run_task``). The completed-missions rule is checked on both.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

import pytest

from mmframework.bt.executor import Executor, TaskResult
from mmframework.errors import MmfError
from mmframework.manager.mission_loop import MissionRuntime, QueueObserver, SendTranscript
from mmframework.plugins import PluginHost
from mmframework.spec.models import VehicleSpec

from .conftest import WorldFactory
from .test_slm_manager import manager_for, opened  # noqa: F401 - the fixture closes the managers

COMPLETED = "completed_missions"


class Moments(QueueObserver):
    """What the loop told, in order."""

    def __init__(self) -> None:
        self.told: list[tuple[object, ...]] = []

    def config_problem(self, problem: str) -> None:
        self.told.append(("config problem", problem))

    def task_start(self, tag: str) -> None:
        self.told.append(("start", tag))

    def stopped(self, tag: str, aborted: bool) -> None:
        self.told.append(("stopped", tag, aborted))

    def task_result(self, result: TaskResult) -> None:
        self.told.append(("result", result.tag, result.status))

    def dropped(self, rest: Sequence[str]) -> None:
        self.told.append(("dropped", *rest))


def runtime_over(executor: Executor, spec: VehicleSpec) -> MissionRuntime:
    """The runtime `mmf send` builds, over the fixture's executor (its world reads the tmp missions file)."""
    operations = executor.spec.operations
    return MissionRuntime(
        executor,
        completed_field=spec.manager.completed_field,
        known=[op.tag for op in operations],
        idle={op.tag: op.description for op in operations if op.subtree is None},
    )


def test_aliases_expand_and_a_stop_message_stops_the_guidance_while_the_queue_goes_on(
    make_world: WorldFactory, spec: VehicleSpec
) -> None:
    world, executor = make_world()
    runtime = runtime_over(executor, spec)
    moments = Moments()
    assert runtime.queue_for(["make move A"], moments) == ["make move black A", "make move red A", "make move white A"]
    queue = runtime.queue_for(["go to NE goal", "stop_mission", "go to NW goal"], moments)
    results = runtime.run_queue(queue, moments)
    assert moments.told == [
        ("start", "go to NE goal"),
        ("result", "go to NE goal", "SUCCESS"),
        ("start", "stop_mission"),
        ("stopped", "stop_mission", False),  # nothing was running: nothing aborted
        ("start", "go to NW goal"),
        ("result", "go to NW goal", "SUCCESS"),
    ]
    assert [r.tag for r in results] == ["go to NE goal", "go to NW goal"]
    assert [m.tag for m in world.history] == ["go to NE goal", "go to NW goal"]  # a stop message is no mission


def test_a_failure_ends_the_queue_unless_keep_going(make_world: WorldFactory, spec: VehicleSpec) -> None:
    _, executor = make_world()
    runtime = runtime_over(executor, spec)
    moments = Moments()
    queue = runtime.queue_for(["make move A", "go to NE goal"], moments)
    runtime.run_queue(queue, moments)
    assert moments.told[-2:] == [
        ("result", "make move black A", "FAILURE"),  # plan A: the buoys were never found
        ("dropped", "make move red A", "make move white A", "go to NE goal"),
    ]
    _, executor = make_world()
    kept = runtime_over(executor, spec)
    results = kept.run_queue(kept.queue_for(["make move A", "go to NE goal"], moments), moments, keep_going=True)
    assert [r.tag for r in results] == ["make move black A", "make move red A", "make move white A", "go to NE goal"]
    assert results[-1].succeeded


def test_an_unknown_tag_is_refused_before_anything_runs(make_world: WorldFactory, spec: VehicleSpec) -> None:
    world, executor = make_world()
    runtime = runtime_over(executor, spec)
    with pytest.raises(MmfError, match=r"unknown mission 'go to the moon' in .*missions.yaml"):
        runtime.queue_for(["go to NE goal", "go to the moon"], Moments())
    assert world.history == []


def test_a_stop_the_world_asks_for_aborts_the_running_task(make_world: WorldFactory, spec: VehicleSpec) -> None:
    world, executor = make_world()
    runtime = runtime_over(executor, spec)
    calls = 0

    def a_stop_message_arrives() -> bool:
        nonlocal calls
        calls += 1
        if calls == 5:
            world.stop("stop_mission received")
        return False  # the caller never asks: the world's own request stops the task

    result = runtime.run_task("central survey", should_stop=a_stop_message_arrives)
    assert result.status == "ABORTED"
    assert runtime.memory[COMPLETED] == []
    # The world's request stays set until the next mission begins; it must not abort that next task.
    assert world.stop_requested()
    assert runtime.run_task("go to NW goal").status == "SUCCESS"
    assert runtime.memory[COMPLETED] == ["go to NW goal"]
    calls = 0
    assert runtime.run_task("central survey", should_stop=a_stop_message_arrives).status == "ABORTED"


def test_the_config_problem_is_told_and_the_last_good_missions_file_runs(
    make_world: WorldFactory, spec: VehicleSpec, missions_path: Path
) -> None:
    _, executor = make_world()
    runtime = runtime_over(executor, spec)
    runtime.queue_for(["go to NE goal"], Moments())  # the good file is read once
    missions_path.write_text(missions_path.read_text().replace("    radius: 2.0", "    radius: -2.0", 1))
    moments = Moments()
    assert runtime.queue_for(["go to NE goal"], moments) == ["go to NE goal"]
    assert len(moments.told) == 1 and moments.told[0][0] == "config problem"
    assert re.search(r"missions\.yaml:\d+: missions\.go to NW goal\.radius:", str(moments.told[0][1]))
    assert runtime.run_task("go to NE goal").succeeded


def test_send_transcript_prints_what_mmf_send_prints(make_world: WorldFactory, spec: VehicleSpec) -> None:
    _, executor = make_world()
    runtime = runtime_over(executor, spec)
    lines: list[str] = []
    transcript = SendTranscript(lines.append)
    runtime.run_queue(runtime.queue_for(["go to NE goal", "stop_mission"], transcript), transcript)
    assert lines[0] == "== go to NE goal"
    assert "Mission 1 started." in lines[1]
    assert lines[-3].startswith("  -> SUCCESS after ") and lines[-3].endswith(" s of mission time")
    assert lines[-2:] == ["== stop_mission", "  guidance stopped"]


# --------------------------------------------------------------------------- the completed-missions rule


def test_rule_based_completed_missions_keep_each_mission_once_in_the_order_it_first_succeeded(
    make_world: WorldFactory, spec: VehicleSpec
) -> None:
    _, executor = make_world()
    runtime = runtime_over(executor, spec)
    moments = Moments()
    queue = ["go to received goal", "map buoy area A", "map buoy area B", "go to received goal"]
    runtime.run_queue(runtime.queue_for(queue, moments), moments, keep_going=True)
    assert ("result", "map buoy area A", "FAILURE") in moments.told
    # The repeated goal stays first; the failed map is not there.
    assert runtime.memory[COMPLETED] == ["go to received goal", "map buoy area B"]


@pytest.mark.usefixtures("opened")
def test_the_slm_manager_keeps_completed_missions_by_the_same_rule(plugin_host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(plugin_host, tmp_path, answers=["yes"])
    manager.handle("go to the received waypoint")
    manager.handle("map the buoy area")  # plan A fails, plan B succeeds
    outcome = manager.handle("go to the received waypoint")  # "already completed. Repeat?" "yes"
    assert outcome.repeat_asked
    assert manager.completed == ["go to received goal", "map buoy area B", "go to received goal"]
    assert manager.memory[COMPLETED] == ["go to received goal", "map buoy area B"]
