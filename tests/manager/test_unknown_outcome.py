"""A task whose outcome is UNKNOWN (a link gave up and the vehicle did not confirm): the manager asks first.

A re-plan after a mission that may still run could queue two missions on the vehicle, so the manager asks the
operator: yes re-plans as after a failure, anything else drops the queue. The tasks run on the real RAMI
world; the runner in between reports the first 'pass through' as a live link would when its vehicle never
answered the cancel (``mmframework.link.tracker``), and runs everything else as it is.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any

import pytest
from rule_model import Rule, RuleModel

from mmframework.bt.executor import Executor, TaskResult
from mmframework.manager import MissionManager, ScriptedOperator
from mmframework.manager.session import open_manager
from mmframework.manager.session_log import read_session_log
from mmframework.memory import MissionMemory
from mmframework.planning import ModelPlanner
from mmframework.plugins import PluginHost, make_host

GATE_0 = "find yellow buoy, find yellow buoy, pass through"
REASON = "the vehicle did not start mission 'pass through' within 5.0 s; it may still run"


class UnconfirmedOnce:
    """Runs tasks on the real executor; the first 'pass through' comes back UNKNOWN, as over a link."""

    def __init__(self, executor: Executor) -> None:
        self.executor = executor
        self.memory: MissionMemory = executor.memory
        self.reported = False

    @property
    def world(self) -> Any:
        return self.executor.world

    @property
    def running_events(self) -> Any:
        return self.executor.running_events

    def run_task(
        self, tag: str, params: Mapping[str, Any] | None = None, *, should_stop: Callable[[], bool] = lambda: False
    ) -> TaskResult:
        if tag == "pass through" and not self.reported:
            self.reported = True
            return TaskResult(tag, "UNKNOWN", (), 0, 0.0, 0.0, reason=REASON)
        return self.executor.run_task(tag, params, should_stop=should_stop)


@pytest.fixture
def host() -> Iterator[PluginHost]:
    yield make_host()


def _manager(host: PluginHost, tmp_path: Path, answers: list[str]) -> MissionManager:
    spec = host.load_vehicle("rami_poc")
    world = host.vehicle_for(spec).make_world(None, 0)
    runner = UnconfirmedOnce(Executor(host.vehicle_for(spec), world, MissionMemory(spec)))
    rules = [Rule("gate", GATE_0, context="failure context: task 'pass through'"), Rule("gate", "pass through")]
    return open_manager(
        host,
        "rami_poc",
        session_dir=tmp_path / "session",
        planner=ModelPlanner(host.vehicle_for(spec), RuleModel(rules)),
        operator=ScriptedOperator(answers),
        runner=runner,
    )


def test_an_unknown_outcome_is_not_replanned_without_the_operator(host: PluginHost, tmp_path: Path) -> None:
    with _manager(host, tmp_path, ["no, wait"]) as manager:
        outcome = manager.handle("cross the gate")
        asked = manager.operator.asked  # type: ignore[attr-defined]
    assert outcome.status == "unknown" and outcome.replans == 0
    assert [(t.tag, t.status) for t in outcome.tasks] == [("pass through", "UNKNOWN")]
    assert [q.kind for q in asked] == ["unknown_outcome"]
    assert "'pass through' may still run on the vehicle (" + REASON + ")" in asked[0].text
    events = [e for e in read_session_log(tmp_path / "session" / "session.jsonl") if e["kind"] == "unknown_outcome"]
    assert [(e["tag"], e["replan"]) for e in events] == [("pass through", False)]
    assert not [e for e in read_session_log(tmp_path / "session" / "session.jsonl") if e["kind"] == "replan"]


def test_the_operator_may_replan_after_an_unknown_outcome(host: PluginHost, tmp_path: Path) -> None:
    with _manager(host, tmp_path, ["yes"]) as manager:
        outcome = manager.handle("cross the gate")
    assert outcome.replans == 1 and outcome.status == "done"
    assert [t.status for t in outcome.tasks] == ["UNKNOWN", "SUCCESS", "SUCCESS", "SUCCESS"]
    assert dataclasses.asdict(outcome.tasks[0])["reason"] == REASON
