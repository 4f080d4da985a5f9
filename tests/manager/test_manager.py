"""Each manager path against real trees and the real RAMI world: clarify, repeat, skip, failure re-plan,
stop, unknown tags, the dialogue cap, the session log and the saved state."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import pytest
from rule_model import Rule, RuleModel

from mmframework.manager import MissionManager, ScriptedOperator
from mmframework.manager.session import open_manager
from mmframework.manager.session_log import read_session_log
from mmframework.manager.state import ManagerState
from mmframework.manager_events import ManagerEvent
from mmframework.planning import ModelPlanner
from mmframework.plugins import PluginHost, make_host

GATE_0 = "find yellow buoy, find yellow buoy, pass through"


OPENED: list[MissionManager] = []


@pytest.fixture
def host() -> Iterator[PluginHost]:
    yield make_host()
    while OPENED:
        OPENED.pop().close()


def manager_for(
    host: PluginHost,
    tmp_path: Path,
    rules: list[Rule],
    answers: tuple[str, ...] | list[str] = (),
    scenario: Path | None = None,
    resume: bool = False,
) -> tuple[MissionManager, RuleModel]:
    spec = host.load_vehicle("rami_poc")
    model = RuleModel(rules)
    manager = open_manager(
        host,
        "rami_poc",
        session_dir=tmp_path / "session",
        scenario=scenario,
        resume=resume,
        planner=ModelPlanner(host.vehicle_for(spec), model),
        operator=ScriptedOperator(answers),
    )
    OPENED.append(manager)
    return manager, model


def test_confident_plan_runs_every_task_and_updates_memory(host: PluginHost, tmp_path: Path) -> None:
    manager, model = manager_for(host, tmp_path, [Rule("gate", GATE_0)])
    outcome = manager.handle("cross the gate")
    assert outcome.status == "done"
    assert [t.tag for t in outcome.tasks] == ["find yellow buoy", "find yellow buoy", "pass through"]
    assert manager.memory["yellow_buoys"] == 2
    assert manager.completed == ["find yellow buoy", "find yellow buoy", "pass through"]
    assert outcome.confidence == 100.0
    # One batch for the plan, one for the 7 OC variants, one for the 5 SRC answers.
    assert model.calls == 3
    saved = ManagerState.load(tmp_path / "session" / "state.json")
    assert saved.memory["yellow_buoys"] == 2 and saved.pending == []


def test_low_confidence_asks_and_replans_with_the_clarification(host: PluginHost, tmp_path: Path) -> None:
    rules = [
        Rule("gate", GATE_0, context="clarification: .*first"),
        Rule("gate", "pass through", reflection="0.0", context="(?m)^command: cross the gate$"),
        Rule("gate", GATE_0),
    ]
    manager, model = manager_for(host, tmp_path, rules, answers=["no, you have to find the buoys first"])
    outcome = manager.handle("cross the gate")
    assert outcome.clarifications == 1
    assert outcome.plan == tuple(GATE_0.split(", "))
    clarified = [p for p in model.prompts if "Clarification: no, you have to find the buoys first" in p]
    assert clarified and "Previous response: pass through" in clarified[0]
    assert outcome.status == "done"


def test_dialogue_is_capped_then_asks_to_rephrase(host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(
        host,
        tmp_path,
        [Rule("gate", "pass through", reflection="0.0", context="(?m)^command: cross the gate$")],
        answers=["hmm", "maybe", "not sure", "ok I will rephrase"],
    )
    # Variants plan differently (the rule only matches the exact command), so CS stays low.
    outcome = manager.handle("cross the gate")
    assert outcome.status == "rephrase"
    assert outcome.clarifications == manager.spec.manager.max_clarification_rounds
    assert outcome.tasks == []
    assert isinstance(manager.operator, ScriptedOperator)
    assert [q.kind for q in manager.operator.asked][-1] == "rephrase"


def test_unknown_tag_is_never_executed(host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(host, tmp_path, [Rule("gate", "fly over the gate")], answers=["a", "b", "c", "d"])
    outcome = manager.handle("cross the gate")
    assert outcome.status == "rephrase"
    assert outcome.tasks == []
    assert all(p.unknown_tags == ("fly over the gate",) for p in outcome.plans)


def test_skip_does_nothing(host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(host, tmp_path, [Rule("photo", "skip")])
    before = manager.memory.as_dict()
    outcome = manager.handle("take a photo of the boat")
    assert outcome.status == "skipped" and outcome.tasks == []
    assert manager.memory.as_dict() == before


def test_skip_inside_a_sequence_moves_on(host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(host, tmp_path, [Rule("gate", "skip, find yellow buoy")])
    outcome = manager.handle("cross the gate")
    assert [t.tag for t in outcome.tasks] == ["find yellow buoy"]


def test_failed_task_replans_with_the_failure_context(host: PluginHost, tmp_path: Path) -> None:
    rules = [Rule("gate", GATE_0, context="failure context: task 'pass through' failed"), Rule("gate", "pass through")]
    manager, model = manager_for(host, tmp_path, rules)
    outcome = manager.handle("cross the gate")
    assert outcome.replans == 1
    assert [(t.tag, t.status) for t in outcome.tasks] == [
        ("pass through", "FAILURE"),
        ("find yellow buoy", "SUCCESS"),
        ("find yellow buoy", "SUCCESS"),
        ("pass through", "SUCCESS"),
    ]
    failure_prompt = next(p for p in model.prompts if "Failure context:" in p)
    assert "gate" in failure_prompt.lower()
    assert outcome.status == "done"


def test_replans_are_limited(host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(host, tmp_path, [Rule("gate", "pass through")])
    outcome = manager.handle("cross the gate")
    assert outcome.status == "failed"
    assert outcome.replans == manager.spec.manager.max_replans
    assert all(t.status == "FAILURE" for t in outcome.tasks)


def test_repeat_yes_runs_the_same_mission(host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(host, tmp_path, [Rule("surface", "surface")], answers=["yes, repeat it"])
    manager.handle("surface")
    outcome = manager.handle("surface again")
    assert outcome.repeat_asked
    assert [t.tag for t in outcome.tasks] == ["surface"]


def test_repeat_no_replans_with_the_repeat_field(host: PluginHost, tmp_path: Path) -> None:
    rules = [Rule("surface", "skip", context="repeat mission: no"), Rule("surface", "surface")]
    manager, model = manager_for(host, tmp_path, rules, answers=["no, do not repeat it"])
    manager.handle("surface")
    outcome = manager.handle("surface again")
    assert outcome.repeat_asked and outcome.status == "skipped"
    assert any("Repeat mission: no, do not repeat it" in p for p in model.prompts)


def test_stop_interrupts_the_running_subtree_at_the_next_tick(host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(host, tmp_path, [Rule("gate", GATE_0)])
    manager.stop_after_ticks = 1
    outcome = manager.handle("cross the gate")
    assert outcome.status == "stopped"
    assert [(t.tag, t.status) for t in outcome.tasks] == [("find yellow buoy", "ABORTED")]
    assert outcome.tasks[0].ticks == 1
    assert list(manager.pending) == []


def test_stop_command_clears_the_queue(host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(host, tmp_path, [])
    assert manager.handle("abort").status == "stopped"


def test_session_log_records_every_step(host: PluginHost, tmp_path: Path) -> None:
    manager, _ = manager_for(host, tmp_path, [Rule("gate", GATE_0)])
    manager.handle("cross the gate")
    kinds = [e["kind"] for e in read_session_log(tmp_path / "session" / "session.jsonl")]
    assert kinds[:2] == ["command", "plan"]
    assert kinds.count("task_start") == 3 and kinds.count("task_result") == 3
    plan = next(e for e in read_session_log(tmp_path / "session" / "session.jsonl") if e["kind"] == "plan")
    assert "Command: cross the gate" in plan["prompt"] and plan["cs"] == 100.0


def test_manager_events_reach_plugins(host: PluginHost, tmp_path: Path) -> None:
    seen: list[str] = []

    class Observer:
        import mmframework

        @mmframework.hookimpl
        def mmf_observe_manager_event(self, event):  # type: ignore[no-untyped-def]
            seen.append(event.kind)

    host.pm.register(Observer(), name="observer")
    manager, _ = manager_for(host, tmp_path, [Rule("photo", "skip")])
    manager.handle("take a photo")
    assert seen == ["command", "plan", "skip"]


def test_resume_restores_memory_completed_and_queue(host: PluginHost, tmp_path: Path) -> None:
    from mmframework.manager.state import PendingTask

    state = ManagerState(
        memory={"target_acquired": True, "yellow_buoys": 2},
        completed=["acquire target"],
        pending=[PendingTask("survey", "map the buoy area"), PendingTask("map area", "map the buoy area")],
    )
    state.save(tmp_path / "session" / "state.json")
    resumed, _ = manager_for(host, tmp_path, [], resume=True)
    assert resumed.memory["target_acquired"] is True and resumed.memory["yellow_buoys"] == 2
    assert resumed.completed == ["acquire target"]
    assert [p.tag for p in resumed.pending] == ["survey", "map area"]
    assert resumed.run_pending() == "done"
    assert resumed.completed == ["acquire target", "survey", "map area"]
    assert read_session_log(tmp_path / "session" / "session.jsonl")[0]["kind"] == "resume"
    assert json.loads((tmp_path / "session" / "state.json").read_text())["pending"] == []


def test_session_report_counts_and_marks_plans_the_operator_did_not_mean() -> None:
    from mmframework.manager.manager import CommandOutcome
    from mmframework.manager.script import SessionReport

    report = SessionReport(
        "t",
        outcomes=[
            CommandOutcome("cross the gate", plan=("pass through",)),
            CommandOutcome("surface", plan=("surface",)),
            CommandOutcome("free text", plan=("skip",)),
        ],
        expected=[["find yellow buoy", "pass through"], ["surface"], None],
    )
    text = report.render()
    assert "plans as meant: 1/2 (50.0%)" in text
    assert "meant: find yellow buoy, pass through" in text
    assert text.count("meant:") == 2  # the summary line and the one wrong plan
    assert report.to_dict()["plans_as_expected"] == 0.5


def test_a_confirmed_plan_runs_even_when_the_replan_differs(host: PluginHost, tmp_path: Path) -> None:
    rules = [
        Rule("gate", GATE_0, context="clarification: yes"),  # the re-plan contradicts the confirmation
        Rule("gate", "pass through", reflection="0.0", context="(?m)^command: cross the gate$"),
    ]
    manager, _ = manager_for(host, tmp_path, rules, answers=["yes, that is correct"])
    events: list[ManagerEvent] = []
    manager.on_event = events.append
    outcome = manager.handle("cross the gate")
    assert outcome.clarifications == 1
    assert outcome.plan == ("pass through",)
    kept = [e.data for e in events if e.kind == "confirmed_plan_kept"]
    assert kept and kept[0]["replanned"] == GATE_0.split(", ")
