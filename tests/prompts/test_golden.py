"""One rendered prompt of each type per bundled vehicle, compared with tests/golden/prompts/.

Regenerate after an intended change with ``UPDATE_GOLDEN=1 pytest tests/prompts/test_golden.py`` and
review the diff.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest

from mmframework.plugins import make_host
from mmframework.prompts import (
    Clarification,
    FailureContext,
    RepeatAnswer,
    available_operations,
    build_prompt,
    paraphrase_prompt,
    self_reflection_prompt,
)

GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "prompts"
UPDATE = os.environ.get("UPDATE_GOLDEN") == "1"
KINDS = ("classic", "clarification", "failure", "repeat", "self_reflection", "paraphrase")


@dataclass(frozen=True)
class Scenario:
    """The situation every golden prompt of a vehicle is rendered for."""

    command: str
    memory: dict[str, Any]
    plan: list[str]
    wrong: list[str]
    clarification: str = "no, that is not what I asked"
    failure_events: list[str] = field(default_factory=lambda: ["Task started.", "Target NOT found.", "Task failed."])


SCENARIOS = {
    "rami_poc": Scenario(
        command="close the valve of the damaged pipe",
        memory={"pipeline_found": True, "damaged_pipe_found": True, "yellow_buoys": 2, "main_pipe_found": True},
        plan=["close valve"],
        wrong=["find given pipeline", "check yellow pipe", "close valve"],
        clarification="no, the damaged pipe is already known",
        failure_events=["Close valve started.", "Valve handle NOT reached.", "The task failed."],
    ),
}


def _generic(vehicle: str, tags: list[str]) -> Scenario:
    # A vehicle without a hand-written scenario: its first dataset request and the tags it declares.
    spec = make_host().load_vehicle(vehicle)
    first = spec.dataset.plans[0]
    command = spec.dataset.requests[first.request].train[0]
    wrong = next((t for t in tags if t not in first.plan), first.plan[0])
    return Scenario(command=command, memory={}, plan=list(first.plan), wrong=[wrong])


def _render(vehicle: str, kind: str) -> str:
    host = make_host()
    entry = host.vehicle(vehicle)
    spec = entry.spec
    tags = available_operations(entry)
    s = SCENARIOS.get(vehicle) or _generic(vehicle, tags)
    queue = [t for t in tags if t not in s.plan][:2]
    if kind == "clarification":
        return build_prompt(
            entry,
            s.memory,
            s.command,
            kind="clarification",
            clarification=Clarification(s.wrong, s.clarification),
        )
    if kind == "failure":
        return build_prompt(
            entry,
            s.memory,
            s.command,
            kind="failure",
            failure=FailureContext(s.plan[0], s.failure_events, queue),
        )
    if kind == "repeat":
        return build_prompt(
            entry, s.memory, s.command, kind="repeat", repeat=RepeatAnswer(s.plan, "no, do something else")
        )
    if kind == "self_reflection":
        return self_reflection_prompt(build_prompt(entry, s.memory, s.command), s.plan, spec=spec)
    if kind == "paraphrase":
        return paraphrase_prompt(s.command, spec=spec)
    return build_prompt(entry, s.memory, s.command)


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("vehicle", ["rami_poc", "zeno_ros"])
def test_prompt_matches_golden_file(vehicle: str, kind: str) -> None:
    rendered = _render(vehicle, kind) + "\n"
    path = GOLDEN / vehicle / f"{kind}.txt"
    if UPDATE:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(rendered, encoding="utf-8")
    assert path.is_file(), f"{path} missing: run UPDATE_GOLDEN=1 pytest {__file__}"
    assert rendered == path.read_text(encoding="utf-8")
