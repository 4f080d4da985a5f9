"""The manager's decision on real RAMI trees: it is logged with every plan, a novel request asks, and an
operation declared `confirm` asks before it runs (a yes runs it, a no drops it)."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from pathlib import Path

import pytest
from rule_model import Rule, RuleModel

from mmframework.confidence.decision import thesis_policy
from mmframework.confidence.novelty import NoveltyIndex
from mmframework.errors import MmfError
from mmframework.manager import MissionManager, ScriptedOperator
from mmframework.manager.script import ScriptStep, SessionScript, run_script
from mmframework.manager.session import open_manager
from mmframework.manager.session_log import read_session_log
from mmframework.manager.state import PendingTask
from mmframework.planning import ModelPlanner
from mmframework.plugins import PluginHost, make_host

OPENED: list[MissionManager] = []
TRAINED = ["cross the gate", "go through the gate", "find the yellow buoys", "surface now", "clear the memory"]


@pytest.fixture
def host() -> Iterator[PluginHost]:
    yield make_host()
    while OPENED:
        OPENED.pop().close()


def manager_for(
    host: PluginHost, tmp_path: Path, rules: list[Rule], answers: list[str], novelty_limit: float | None = None
) -> MissionManager:
    spec = host.load_vehicle("rami_poc")
    policy = dataclasses.replace(thesis_policy(spec), novelty_limit=novelty_limit)
    novelty = NoveltyIndex.build(TRAINED) if novelty_limit is not None else None
    manager = open_manager(
        host,
        "rami_poc",
        session_dir=tmp_path / "session",
        planner=ModelPlanner(host.vehicle_for(spec), RuleModel(rules), novelty=novelty),
        operator=ScriptedOperator(answers),
        policy=policy,
    )
    OPENED.append(manager)
    return manager


def questions(manager: MissionManager) -> list[str]:
    assert isinstance(manager.operator, ScriptedOperator)
    return [q.kind for q in manager.operator.asked]


def test_clear_memory_asks_and_a_no_drops_it(host: PluginHost, tmp_path: Path) -> None:
    manager = manager_for(host, tmp_path, [Rule("memory", "clear memory")], answers=["no, keep it"])
    manager.memory.update({"yellow_buoys": 2}, source="test")
    outcome = manager.handle("clear the memory")
    assert questions(manager) == ["confirm"]
    assert outcome.tasks == [] and outcome.declined == ["clear memory"]
    assert manager.memory["yellow_buoys"] == 2
    events = read_session_log(tmp_path / "session" / "session.jsonl")
    (plan,) = [e for e in events if e["kind"] == "plan"]
    assert plan["decision"]["action"] == "execute"
    assert [r["code"] for r in plan["decision"]["reasons"]] == ["confirm_always"]
    (confirm,) = [e for e in events if e["kind"] == "confirm"]
    assert confirm["tag"] == "clear memory" and confirm["run"] is False


def test_clear_memory_runs_after_a_yes(host: PluginHost, tmp_path: Path) -> None:
    manager = manager_for(host, tmp_path, [Rule("memory", "clear memory")], answers=["yes"])
    manager.memory.update({"yellow_buoys": 2}, source="test")
    outcome = manager.handle("clear the memory")
    assert questions(manager) == ["confirm"]
    assert [t.tag for t in outcome.tasks] == ["clear memory"] and outcome.tasks[0].status == "SUCCESS"
    assert manager.memory["yellow_buoys"] == 0


def test_a_novel_request_asks_even_when_the_plan_is_consistent(host: PluginHost, tmp_path: Path) -> None:
    # Every variant plans `surface` and self-reflection says 1.0: CS 100, yet nothing like it was trained on.
    rules = [Rule("garage", "surface", context="clarification: .*garage"), Rule("garage", "surface")]
    answers = ["no, that was not for you", "hmm", "nothing", "fine"]
    manager = manager_for(host, tmp_path, rules, answers=answers, novelty_limit=0.5)
    outcome = manager.handle("open the garage door")
    assert questions(manager)[0] == "clarify"
    assert isinstance(manager.operator, ScriptedOperator)
    assert "unlike anything trained on" in manager.operator.asked[0].text
    assert outcome.tasks == []
    first = outcome.plans[0]
    assert first.cs == 100.0 and first.similarity is not None and first.similarity < 0.5
    assert first.decision is not None and first.decision.action == "clarify"


def test_a_trained_phrasing_runs_without_a_question(host: PluginHost, tmp_path: Path) -> None:
    manager = manager_for(host, tmp_path, [Rule("surface", "surface")], answers=[], novelty_limit=0.5)
    outcome = manager.handle("surface now")
    assert questions(manager) == [] and [t.tag for t in outcome.tasks] == ["surface"]
    assert outcome.plans[0].similarity == pytest.approx(1.0, abs=1e-3)


def test_a_resumed_queue_asks_the_script_before_a_confirm_always_task(host: PluginHost, tmp_path: Path) -> None:
    first = manager_for(host, tmp_path, [], answers=[])
    first.memory.update({"yellow_buoys": 2}, source="test")
    first.pending.append(PendingTask("clear memory", "clear the memory"))
    first.save_state()
    first.close()
    spec = host.load_vehicle("rami_poc")
    resumed = open_manager(
        host,
        "rami_poc",
        session_dir=tmp_path / "session",
        resume=True,
        planner=ModelPlanner(host.vehicle_for(spec), RuleModel([Rule("surface", "surface")])),
    )
    OPENED.append(resumed)
    script = SessionScript(name="resume", default_answer="no", steps=[ScriptStep(command="surface")])
    report = run_script(resumed, script)
    assert resumed.memory["yellow_buoys"] == 2 and not resumed.pending
    events = read_session_log(tmp_path / "session" / "session.jsonl")
    (confirm,) = [e for e in events if e["kind"] == "confirm"]
    assert confirm["tag"] == "clear memory" and confirm["answer"] == "no" and confirm["run"] is False
    assert [t.tag for o in report.outcomes for t in o.tasks] == ["surface"]


def test_the_fitted_scheme_without_a_fit_is_one_line(
    host: PluginHost, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("MMF_CACHE_DIR", str(tmp_path / "empty-cache"))
    spec = host.load_vehicle("rami_poc")
    with pytest.raises(MmfError, match=r"no fitted decision .*run `mmf calibrate rami_poc`"):
        open_manager(
            host,
            "rami_poc",
            session_dir=tmp_path / "session",
            planner=ModelPlanner(host.vehicle_for(spec), RuleModel([])),
            decision_scheme="fitted",
        )
