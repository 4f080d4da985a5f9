"""Every manager event in the operator's words, in the terminal chat as in the console: no raw field dump."""

from __future__ import annotations

import io
import re
from pathlib import Path
from typing import Any

import pytest
from every_event import COMMANDS, RULES, every_event
from rule_model import RuleModel

from mmframework.confidence.decision import DecisionPolicy, FittedDecision, decide
from mmframework.manager.chat import CHAT_QUIET, describe, run_chat
from mmframework.manager.event_words import described_kinds, event_words, plain
from mmframework.manager.session import open_manager
from mmframework.manager_events import EVENT_KINDS, ManagerEvent
from mmframework.planning import ModelPlanner
from mmframework.plugins import make_host

RAW = re.compile(r"[\[\]{}]")
LONG_FLOAT = re.compile(r"\d\.\d{3,}")


def faults(lines: list[str]) -> list[str]:
    return [line for line in lines if RAW.search(line) or LONG_FLOAT.search(line)]


@pytest.fixture(scope="module")
def events(tmp_path_factory: pytest.TempPathFactory) -> list[dict[str, Any]]:
    return every_event(make_host(), tmp_path_factory.mktemp("every-event"))


def test_every_kind_has_words_of_its_own() -> None:
    assert described_kinds() == set(EVENT_KINDS)


def test_the_chat_prints_every_event_in_words(events: list[dict[str, Any]]) -> None:
    printed: list[str] = []
    for event in events:
        said = describe(ManagerEvent(event["kind"], {k: v for k, v in event.items() if k not in ("kind", "time")}))
        assert (said is None) == (event["kind"] in CHAT_QUIET)
        printed += said.splitlines() if said else []
        printed += event_words(event).lines()
    assert faults(printed) == []
    assert "link lost: nothing on /odom for 3.0 s (the link allows 3.0 s)" in printed
    assert "'clear memory' dropped: not confirmed" in printed


def test_a_chat_session_reads_as_words_from_command_to_memory(tmp_path: Path) -> None:
    host = make_host()
    spec = host.load_vehicle("rami_poc")
    manager = open_manager(
        host, "rami_poc", session_dir=tmp_path / "chat", planner=ModelPlanner(host.vehicle_for(spec), RuleModel(RULES))
    )
    typed = [line for command, answers in COMMANDS for line in (command, *answers)]
    written: list[str] = []
    try:
        run_chat(manager, io.StringIO("\n".join([*typed, "/memory", "/tasks", "/quit"]) + "\n"), written.append)
    finally:
        manager.close()
    lines = [line for text in written for line in text.splitlines()]
    assert faults(lines) == []
    assert any(line.startswith("? I would run: find yellow buoy (confidence") for line in lines)
    assert "  target_acquired: no" in lines and "  ring: untouched" in lines  # /memory: cleared by the confirmed run
    assert "completed: find yellow buoy, surface, surface, survey, clear memory" in lines
    assert "'pass through' failed again; giving up after 2 re-plans" in lines


def test_a_fitted_decision_says_its_score_and_threshold_rounded() -> None:
    fitted = FittedDecision((0.1, 2.0, 3.0, 1.5), 61.803398, 0.41421356, "dev", 100, 0.05)
    policy = DecisionPolicy("fitted", 0.8, 61.803398, "skip", fitted=fitted, novelty_limit=0.41421356)
    decision = decide(["survey"], [], policy, oc=57.142857, src=33.333333, similarity=0.31830988)
    words = event_words(
        {
            "kind": "plan",
            "tags": ["survey"],
            "oc": 57.142857,
            "src": 33.3,
            "cs": 52.38,
            "similarity": 0.31830988,
            "decision": decision.as_dict(),
            "seconds": 0.123456,
        }
    )
    # sigmoid(0.1 + 2 * 0.571 + 3 * 0.333 + 1.5 * 0.318) = 0.938: 94 in whole percent
    assert words.decision == (
        "asks you first: unlike anything trained on (similarity 0.32 below 0.41); decision score 94, threshold 61.8"
    )
    assert words.line.startswith("plan: survey (OC 57, SRC 33, CS 52) -> asks you first")
    assert words.details == ("similarity to the training commands 0.32", "planned in 0.12 s")


def test_plain_values_have_no_structures_and_at_most_two_decimals() -> None:
    assert plain({"a_b": [1.23456, True], "c": None}) == "a b 1.23, yes; c -"
    assert (plain(123.456), plain(0.5), plain([])) == ("123", "0.5", "none")
    unknown = event_words({"kind": "new_kind", "time": 1.0, "ratio": 0.33333, "inner": {"x": 1}})
    assert unknown.line == "new kind: ratio 0.33"
