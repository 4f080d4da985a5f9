"""The per-type prompt builders render the thesis's prompt layouts exactly."""

from __future__ import annotations

from pathlib import Path

import pytest

from mmframework.errors import SpecError
from mmframework.prompts import (
    Clarification,
    FailureContext,
    RepeatAnswer,
    clarification_prompt,
    classic_prompt,
    failure_prompt,
    paraphrase_prompt,
    repeat_prompt,
    self_reflection_prompt,
)
from mmframework.spec import VehicleSpec

from .conftest import write_spec

OPS = ["find buoy", "pass gate", "skip"]
INSTRUCTION = (
    "Instruction: Generate a comma separated tasks sequence from the available operations to satisfy the command"
)


def test_classic_prompt_has_one_field_per_line(toy_spec: VehicleSpec) -> None:
    prompt = classic_prompt(toy_spec, OPS, ["1 of 2 buoys found"], "cross the gate")
    assert prompt == (
        "Available operations: find buoy, pass gate, skip\n"
        "Current knowledge: 1 of 2 buoys found.\n"
        "Command: cross the gate\n" + INSTRUCTION
    )


def test_classic_prompt_accepts_operations_and_joins_sentences(toy_spec: VehicleSpec) -> None:
    prompt = classic_prompt(toy_spec, toy_spec.operations, ["A", "B."], "go")
    assert prompt.splitlines()[:2] == ["Available operations: find buoy, pass gate, skip", "Current knowledge: A. B."]


@pytest.mark.parametrize("context", [[], ["", "  "]])
def test_empty_context_renders_the_spec_text(toy_spec: VehicleSpec, context: list[str]) -> None:
    assert "Current knowledge: nothing relevant\n" in classic_prompt(toy_spec, OPS, context, "go")


def test_clarification_prompt_adds_previous_response_and_clarification(toy_spec: VehicleSpec) -> None:
    clarification = Clarification(["pass gate"], "no buoy is known yet")
    prompt = clarification_prompt(toy_spec, OPS, [], "cross the gate", clarification)
    assert prompt.splitlines()[2:] == [
        "Command: cross the gate",
        "Previous response: pass gate",
        "Clarification: no buoy is known yet",
        INSTRUCTION + ", paying attention to the clarification",
    ]


def test_failure_prompt_follows_the_thesis_layout(toy_spec: VehicleSpec) -> None:
    failure = FailureContext("find buoy", ["Survey started.", "Buoy NOT found."], ["pass gate", "skip"])
    prompt = failure_prompt(toy_spec, OPS, [], "cross the gate", failure)
    assert prompt.splitlines()[2:] == [
        "Command: cross the gate",
        "Failure context: Task 'find buoy' failed.",
        "Survey started. | Buoy NOT found.",
        "Remaining tasks were: pass gate, skip.",
        INSTRUCTION,
    ]


def test_failure_prompt_wording_comes_from_the_labels(tmp_path: Path) -> None:
    labels = {"task": "Mission", "remaining": "Remaining missions were"}
    spec = write_spec(tmp_path, prompts={"labels": labels})
    prompt = failure_prompt(spec, OPS, [], "go", FailureContext("make move black A", ["The mission failed."], []))
    assert "Failure context: Mission 'make move black A' failed.\nThe mission failed.\n" in prompt
    assert "Remaining missions were: none.\n" in prompt


def test_failure_prompt_without_events_has_no_blank_line(toy_spec: VehicleSpec) -> None:
    prompt = failure_prompt(toy_spec, OPS, [], "go", FailureContext("find buoy", []))
    assert "\n\n" not in prompt
    assert "Failure context: Task 'find buoy' failed.\nRemaining tasks were: none." in prompt


def test_repeat_prompt_adds_previous_response_and_answer(toy_spec: VehicleSpec) -> None:
    prompt = repeat_prompt(toy_spec, OPS, [], "cross the gate", RepeatAnswer(["pass gate"], "no, do the next one"))
    assert prompt.splitlines()[3:] == [
        "Previous response: pass gate",
        "Repeat mission: no, do the next one",
        INSTRUCTION,
    ]


def test_self_reflection_prompt_is_the_thesis_question() -> None:
    prompt = self_reflection_prompt("BASE", ["find buoy", "pass gate"])
    assert prompt == (
        "BASE\n"
        'You previously generated this plan step: "find buoy, pass gate".\n'
        "Question: Was this step correct, not sure, or incorrect based on the available operations and current "
        "knowledge?\n"
        "Answer only with:\n"
        "- 1.0 if correct\n"
        "- 0.5 if not sure\n"
        "- 0.0 if incorrect"
    )


def test_paraphrase_prompt_names_the_command() -> None:
    prompt = paraphrase_prompt("cross the gate")
    assert prompt.startswith("Paraphrase the following command")
    assert "keep its meaning: cross the gate" in prompt


def test_template_override_is_relative_to_the_spec_file(tmp_path: Path) -> None:
    (tmp_path / "prompts").mkdir()
    (tmp_path / "prompts" / "classic.j2").write_text("{{ command }} | {{ context }} | {{ operations | length }}\n")
    spec = write_spec(tmp_path, prompts={"templates": {"classic": "prompts/classic.j2"}})
    assert classic_prompt(spec, OPS, [], "go") == "go | nothing relevant | 3"


def test_override_with_an_undefined_name_names_the_file(tmp_path: Path) -> None:
    (tmp_path / "bad.j2").write_text("{{ no_such_name }}")
    # Loading renders every override once with sample values, so `mmf validate` already reports it.
    with pytest.raises(SpecError, match=r"bad\.j2: prompts\.templates\.paraphrase: .*undefined"):
        write_spec(tmp_path, prompts={"templates": {"paraphrase": "bad.j2"}})


def test_override_removed_after_loading_is_reported(tmp_path: Path) -> None:
    (tmp_path / "gone.j2").write_text("x")
    spec = write_spec(tmp_path, prompts={"templates": {"repeat": "gone.j2"}})
    (tmp_path / "gone.j2").unlink()
    with pytest.raises(SpecError, match=r"gone\.j2: cannot read prompt template"):
        repeat_prompt(spec, OPS, [], "go", RepeatAnswer(["skip"], "yes"))


def test_override_edits_are_picked_up(tmp_path: Path) -> None:
    template = tmp_path / "classic.j2"
    template.write_text("one")
    spec = write_spec(tmp_path, prompts={"templates": {"classic": "classic.j2"}})
    assert classic_prompt(spec, OPS, [], "go") == "one"
    template.write_text("two, edited")
    assert classic_prompt(spec, OPS, [], "go") == "two, edited"
