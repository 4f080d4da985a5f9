"""Executor: tick loop semantics, decorators on mission time, memory on the blackboard, stop, events."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import py_trees
import pytest
from py_trees.common import Status

from mmframework.bt.clock import SimulatedClock, WallClock
from mmframework.bt.errors import TaskError
from mmframework.bt.executor import Executor, TaskResult
from mmframework.bt.task_events import LOG_TOPIC, MEMORY_TOPIC, STATUS_TOPIC, events_as_sentences, status_change
from mmframework.catalogue import NoHooks, Vehicle
from mmframework.memory import MissionMemory
from mmframework.spec.models import Operation, VehicleSpec

from .conftest import leaf, toy_spec

Run = Callable[..., TaskResult]


def _logs(result: TaskResult) -> list[tuple[str, str, str]]:
    return [(e.level, e.node, e.text) for e in result.events if e.topic == LOG_TOPIC]


def _changes(result: TaskResult, node: str) -> list[str]:
    return [e.text for e in result.events if e.topic == STATUS_TOPIC and e.node == node]


# --------------------------------------------------------------------------- composites and decorators


def test_retry_recovers_from_transient_failures(run: Run) -> None:
    result = run({"flaky_task": {"type": "retry", "attempts": 3, "child": leaf("test.flaky", failures=2)}})
    assert result.status == "SUCCESS"
    assert result.ticks == 6  # two ticks per attempt
    assert _logs(result) == [
        ("WARN", "flaky", "attempt 1 failed"),
        ("WARN", "flaky", "attempt 2 failed"),
        ("INFO", "flaky", "attempt 3 worked"),
    ]
    assert _changes(result, "flaky") == [
        "INVALID -> RUNNING",
        "RUNNING -> FAILURE",
        "FAILURE -> RUNNING",
        "RUNNING -> FAILURE",
        "FAILURE -> RUNNING",
        "RUNNING -> SUCCESS",
    ]
    assert result.failed_step is None and result.reason == ""


def test_retry_gives_up_after_its_attempts(run: Run) -> None:
    result = run({"flaky_task": {"type": "retry", "attempts": 2, "child": leaf("test.flaky", failures=5)}})
    assert result.status == "FAILURE"
    assert result.ticks == 4
    assert result.failed_step == "flaky"
    assert result.reason == "attempt 2 failed"


def test_timeout_counts_mission_time_not_wall_time(registry: Any) -> None:
    spec = toy_spec({"slow": {"type": "timeout", "duration": 5, "child": leaf("core.wait", ticks=1000)}})
    executor = Executor(spec, behaviours=registry, tick_period=0.5)
    began = time.monotonic()
    result = executor.run_task("slow")
    assert time.monotonic() - began < 5  # the simulated clock never sleeps
    assert result.status == "FAILURE"
    assert result.ticks == 11  # ticks at 0.0, 0.5, ... 5.0; at 5.0 the time is up
    assert result.started == 0.0 and result.finished == 5.5
    assert _logs(result) == [("WARN", "slow", "'wait' timed out after 5 s of mission time")]
    assert _changes(result, "wait")[-1] == "RUNNING -> INVALID"
    # The timeout is the root, so the task itself failed and no step below it did.
    assert result.failed_step is None
    assert result.reason == "'wait' timed out after 5 s of mission time"


def test_timeout_lets_a_quick_child_through(run: Run) -> None:
    result = run({"quick": {"type": "timeout", "duration": 10, "child": leaf("core.wait", ticks=3)}})
    assert result.status == "SUCCESS" and result.ticks == 3


@pytest.mark.parametrize(
    ("kind", "child", "expected"),
    [
        ("inverter", "core.fail", "SUCCESS"),
        ("inverter", "core.succeed", "FAILURE"),
        ("success_is_failure", "core.succeed", "FAILURE"),
        ("failure_is_success", "core.fail", "SUCCESS"),
        ("failure_is_success", "core.succeed", "SUCCESS"),
    ],
)
def test_status_decorators(kind: str, child: str, expected: str, run: Run) -> None:
    assert run({"root": {"type": kind, "child": leaf(child)}}).status == expected


def test_running_is_failure(run: Run) -> None:
    result = run({"root": {"type": "running_is_failure", "child": leaf("core.wait", ticks=3)}})
    assert result.status == "FAILURE" and result.ticks == 1


def test_repeat_needs_that_many_successes(run: Run) -> None:
    result = run({"root": {"type": "repeat", "attempts": 3, "child": leaf("core.succeed", ticks=2)}})
    assert result.status == "SUCCESS" and result.ticks == 6


def test_one_shot_runs_its_child_once_per_executor(registry: Any) -> None:
    spec = toy_spec({"once": {"type": "one_shot", "child": leaf("core.log", message="done once")}})
    executor = Executor(spec, behaviours=registry)
    first, second = executor.run_task("once"), executor.run_task("once")
    assert first.status == second.status == "SUCCESS"
    assert [t for _, _, t in _logs(first)] == ["done once"]
    assert _logs(second) == []  # the one-shot bounced with its remembered status


@pytest.mark.parametrize(("policy", "ticks"), [("success_on_all", 4), ("success_on_one", 2)])
def test_parallel_policies(policy: str, ticks: int, run: Run) -> None:
    tree = {
        "type": "parallel",
        "policy": policy,
        "children": [leaf("core.wait", ticks=2, name="short"), leaf("core.wait", ticks=4, name="long")],
    }
    result = run({"both": tree})
    assert result.status == "SUCCESS" and result.ticks == ticks


def test_parallel_fails_when_a_child_fails(run: Run) -> None:
    tree = {"type": "parallel", "children": [leaf("core.wait", ticks=5), leaf("core.fail", ticks=2, message="no")]}
    result = run({"both": tree})
    assert result.status == "FAILURE" and result.ticks == 2
    assert result.failed_step == "fail"
    assert _changes(result, "wait")[-1] == "RUNNING -> INVALID"


def test_selector_falls_back(run: Run) -> None:
    tree = {
        "type": "selector",
        "children": [leaf("core.fail", message="first way blocked"), leaf("core.log", message="second way taken")],
    }
    result = run({"either": tree})
    assert result.status == "SUCCESS"
    assert [t for _, _, t in _logs(result)] == ["first way blocked", "second way taken"]


# --------------------------------------------------------------------------- memory


def test_memory_round_trip_through_the_blackboard(registry: Any) -> None:
    spec = toy_spec(
        {
            "count_up": {
                "type": "sequence",
                "children": [
                    leaf("core.check_memory", field="count", at_least=1, message="count too low"),
                    leaf("test.increment", colour="red"),
                    leaf("core.set_memory", field="flag", value=True),
                    leaf("core.check_memory", field="colours", contains="red"),
                ],
            }
        }
    )
    memory = MissionMemory(spec, {"count": 1, "colours": ["blue"]})
    result = Executor(spec, behaviours=registry, memory=memory).run_task("count up")
    assert result.status == "SUCCESS"
    assert memory.as_dict() == {"count": 2, "flag": True, "colours": ["blue", "red"]}
    assert result.memory_changes == {"count": (1, 2), "flag": (False, True), "colours": (["blue"], ["blue", "red"])}
    assert py_trees.blackboard.Blackboard.get("/memory/count") == 2
    texts = [e.text for e in result.events if e.topic == MEMORY_TOPIC]
    assert texts == ["count: 1 -> 2", "flag: False -> True", "colours: ['blue'] -> ['blue', 'red']"]


def test_memory_is_published_fresh_for_every_task(registry: Any) -> None:
    spec = toy_spec({"check": leaf("core.check_memory", field="count", equals=3, message="count is not 3")})
    memory = MissionMemory(spec)
    executor = Executor(spec, behaviours=registry, memory=memory)
    assert executor.run_task("check").status == "FAILURE"
    memory.update({"count": 3})  # e.g. the manager, between tasks
    assert executor.run_task("check").status == "SUCCESS"


def test_reset_memory_restores_defaults(registry: Any) -> None:
    spec = toy_spec({"forget": leaf("core.reset_memory")})
    memory = MissionMemory(spec, {"count": 4, "flag": True, "colours": ["red"]})
    result = Executor(spec, behaviours=registry, memory=memory).run_task("forget")
    assert memory.as_dict() == {"count": 0, "flag": False, "colours": []}
    assert [t for _, _, t in _logs(result)] == ["Mission memory cleared."]


def test_a_bad_memory_write_stops_the_tree_and_names_the_field(registry: Any) -> None:
    spec = toy_spec({"bad": {"type": "sequence", "children": [leaf("test.bad_writer")]}})
    memory = MissionMemory(spec)
    executor = Executor(spec, behaviours=registry, memory=memory)
    with pytest.raises(TaskError, match=r"task 'bad': .*'count' is 99, above maximum 5"):
        executor.run_task("bad")
    assert memory["count"] == 0
    assert all(node.status == Status.INVALID for node in executor.tree("bad").root.iterate())


def test_stray_keys_under_the_memory_namespace_are_dropped(registry: Any) -> None:
    py_trees.blackboard.Blackboard.set("/memory/other_vehicle_field", 1)
    spec = toy_spec({"noop": leaf("core.succeed")})
    assert Executor(spec, behaviours=registry).run_task("noop").status == "SUCCESS"
    assert not py_trees.blackboard.Blackboard.exists("/memory/other_vehicle_field")


# --------------------------------------------------------------------------- stop, limits, errors


def test_stop_lands_at_the_next_tick_and_stops_the_tree(registry: Any) -> None:
    spec = toy_spec({"long": {"type": "sequence", "children": [leaf("core.wait", ticks=10), leaf("core.succeed")]}})
    executor = Executor(spec, behaviours=registry)
    asked = 0

    def should_stop() -> bool:
        nonlocal asked
        asked += 1
        return asked > 2  # the operator says stop during the second tick

    result = executor.run_task("long", should_stop=should_stop)
    assert result.status == "ABORTED"
    assert result.ticks == 2 and asked == 3
    assert result.reason == "stopped before the next tick"
    assert all(node.status == Status.INVALID for node in executor.tree("long").root.iterate())
    assert _changes(result, "wait") == ["INVALID -> RUNNING", "RUNNING -> INVALID"]
    assert _changes(result, "long") == ["INVALID -> RUNNING", "RUNNING -> INVALID"]
    assert events_as_sentences(result)[-1] == "Task 'long' was aborted."


def test_stop_before_the_first_tick(run: Run) -> None:
    result = run({"long": leaf("core.wait", ticks=10)}, should_stop=lambda: True)
    assert result.status == "ABORTED" and result.ticks == 0 and result.events == ()


def test_tick_limit_fails_the_task(run: Run) -> None:
    result = run({"long": leaf("core.wait", ticks=100)}, max_ticks=5)
    assert result.status == "FAILURE" and result.ticks == 5
    assert result.reason == "still running after 5 ticks"
    assert _logs(result)[-1] == ("ERROR", "wait", "Task still running after 5 ticks.")


def test_skip_and_unknown_tags_are_not_executable(registry: Any) -> None:
    executor = Executor(toy_spec({"noop": leaf("core.succeed")}), behaviours=registry)
    with pytest.raises(TaskError, match=r"operation 'skip' has no subtree \(subtree: null\) and cannot be executed"):
        executor.run_task("skip")
    with pytest.raises(TaskError, match=r"unknown operation tag 'fly' \(known: noop, skip\)"):
        executor.run_task("fly")


def test_params_merge_defaults_and_are_checked(registry: Any) -> None:
    spec = toy_spec(
        {"go": leaf("core.succeed")},
        operations=[
            {
                "tag": "go",
                "description": "goes",
                "subtree": "go",
                "parameters": [
                    {"name": "speed", "type": "float", "default": 1.0},
                    {"name": "colour", "default": "red"},
                ],
            }
        ],
    )
    executor = Executor(spec, behaviours=registry)
    result = executor.run_task("go", {"speed": 2})
    assert result.params == {"speed": 2, "colour": "red"}
    with pytest.raises(TaskError, match=r"operation 'go' has no parameter 'depth' \(known: speed, colour\)"):
        executor.run_task("go", {"depth": 3})
    with pytest.raises(TaskError, match=r"parameter 'speed' must be float, got str 'fast'"):
        executor.run_task("go", {"speed": "fast"})
    with pytest.raises(TaskError, match=r"parameter 'speed' must be float, got bool True"):
        executor.run_task("go", {"speed": True})


def test_extra_operations_are_looked_up_at_call_time(registry: Any) -> None:
    spec = toy_spec({"noop": leaf("core.log", message="extra ran")})
    extra = [Operation(tag="late tag", description="added later", subtree="noop")]

    class LateOperations(NoHooks):
        def extra_operations(self, spec: VehicleSpec) -> list[Operation]:
            return extra

    executor = Executor(Vehicle(spec, behaviours=registry, hooks=LateOperations()))
    assert executor.run_task("late tag").status == "SUCCESS"


def test_behaviour_exceptions_propagate_after_stopping_the_tree(registry: Any) -> None:
    class Broken(py_trees.behaviour.Behaviour):
        def update(self) -> Status:
            raise RuntimeError("sensor driver crashed")

    spec = toy_spec({"crash": {"type": "sequence", "children": [leaf("core.wait"), leaf("test.broken")]}})
    executor = Executor(spec, behaviours={**registry, "test.broken": lambda name, context: Broken(name)})
    with pytest.raises(RuntimeError, match="sensor driver crashed"):
        executor.run_task("crash")
    assert executor.tree("crash").root.status == Status.INVALID


def test_bad_tick_period() -> None:
    with pytest.raises(ValueError, match="tick_period must be positive"):
        Executor(toy_spec({"noop": leaf("core.succeed")}), behaviours={}, tick_period=0)


# --------------------------------------------------------------------------- events and clocks


def test_events_in_order_with_mission_timestamps(registry: Any) -> None:
    spec = toy_spec(
        {
            "story": {
                "type": "sequence",
                "children": [
                    leaf("core.log", message="Mission started.", name="start"),
                    leaf("core.wait", ticks=2),
                    leaf("core.log", message="Mission done.", level="warn", name="end"),
                ],
            }
        }
    )
    result = Executor(spec, behaviours=registry, tick_period=2.0).run_task("story")
    assert result.status == "SUCCESS" and result.ticks == 2
    assert [(e.time_ns, e.node, e.text) for e in result.events] == [
        (0, "start", "Mission started."),
        (0, "start", "INVALID -> SUCCESS"),
        (0, "wait", "INVALID -> RUNNING"),
        (0, "story", "INVALID -> RUNNING"),
        (2_000_000_000, "wait", "RUNNING -> SUCCESS"),
        (2_000_000_000, "end", "Mission done."),
        (2_000_000_000, "end", "INVALID -> SUCCESS"),
        (2_000_000_000, "story", "RUNNING -> SUCCESS"),
    ]
    assert result.events[5].level == "WARN"
    assert result.started == 0.0 and result.finished == 4.0
    times = [e.time_ns for e in result.events]
    assert times == sorted(times)
    assert status_change(result.events[4]) == ("RUNNING", "SUCCESS")


def test_a_second_run_starts_from_invalid_and_continues_the_clock(registry: Any) -> None:
    clock = SimulatedClock(100.0)
    spec = toy_spec({"noop": leaf("core.succeed", ticks=2)})
    executor = Executor(spec, behaviours=registry, clock=clock)
    first, second = executor.run_task("noop"), executor.run_task("noop")
    assert (first.started, first.finished, second.started, second.finished) == (100.0, 102.0, 102.0, 104.0)
    assert _changes(second, "succeed") == ["INVALID -> RUNNING", "RUNNING -> SUCCESS"]


def test_the_world_clock_is_the_mission_clock(registry: Any) -> None:
    class World:
        clock = SimulatedClock(50.0)

    world = World()
    executor = Executor(toy_spec({"noop": leaf("core.wait", ticks=3)}), world, behaviours=registry)
    assert executor.context.world is world
    result = executor.run_task("noop")
    assert result.started == 50.0 and world.clock.now() == 53.0


def test_realtime_paces_ticks_on_the_wall_clock(registry: Any) -> None:
    executor = Executor(
        toy_spec({"noop": leaf("core.wait", ticks=3)}), behaviours=registry, tick_period=0.01, realtime=True
    )
    assert isinstance(executor.clock, WallClock)
    result = executor.run_task("noop")
    assert result.status == "SUCCESS" and result.finished - result.started >= 0.02


def test_events_as_sentences_tells_the_failure(run: Run) -> None:
    tree = {
        "type": "sequence",
        "children": [
            leaf("core.log", message="Survey operations are underway."),
            leaf("core.log", message="noise", level="debug"),
            leaf("core.fail", name="check gate known", message="Task FAILED - gate position unknown"),
        ],
    }
    result = run({"pass_through": tree})
    assert events_as_sentences(result) == [
        "Task 'pass through' started.",
        "Survey operations are underway.",
        "Task FAILED - gate position unknown",
        "Step 'check gate known' failed.",
        "Task 'pass through' failed.",
    ]
    assert events_as_sentences(result, min_level="WARN")[1] == "Task FAILED - gate position unknown"
    assert result.to_dict()["failed_step"] == "check gate known"
    assert result.to_dict()["events"][0]["text"] == "Survey operations are underway."


def test_succeeded_task_sentences(run: Run) -> None:
    result = run({"noop": leaf("core.log", message="All good.")})
    assert result.succeeded
    assert events_as_sentences(result) == ["Task 'noop' started.", "All good.", "Task 'noop' succeeded."]
