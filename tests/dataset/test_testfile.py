"""External test files: every malformed case is one DatasetError naming file, line and field."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from mmframework.dataset import Case, case_to_prompt, read_test_file
from mmframework.errors import DatasetError
from mmframework.prompts import Clarification, FailureContext, build_prompt
from mmframework.spec import VehicleSpec

GOOD: dict[str, Any] = {"command": "cross the gate", "memory": {"buoys": 1}, "expected": ["find buoy", "pass gate"]}


def _write(tmp_path: Path, *lines: Any) -> Path:
    path = tmp_path / "cases.jsonl"
    text = "\n".join(line if isinstance(line, str) else json.dumps(line) for line in lines)
    path.write_text(text + "\n", encoding="utf-8")
    return path


def test_reads_every_prompt_type(tmp_path: Path, toy_spec: VehicleSpec) -> None:
    path = _write(
        tmp_path,
        GOOD,
        "",
        {**GOOD, "prompt_type": "clarification", "previous_response": ["pass gate"], "clarification": "one is missing"},
        {
            **GOOD,
            "prompt_type": "failure",
            "failure": {
                "task": "find buoy",
                "events": ["Survey started.", "Buoy NOT found."],
                "remaining": ["pass gate"],
            },
        },
        {**GOOD, "prompt_type": "repeat", "previous_response": ["pass gate"], "repeat": "no"},
    )
    cases = read_test_file(path, toy_spec)
    assert [c.prompt_type for c in cases] == ["classic", "clarification", "failure", "repeat"]
    assert cases[0] == Case(command="cross the gate", expected=("find buoy", "pass gate"), memory={"buoys": 1})
    assert cases[2].failure == FailureContext("find buoy", ["Survey started.", "Buoy NOT found."], ["pass gate"])


def test_case_to_prompt_builds_the_managers_prompt(tmp_path: Path, toy_spec: VehicleSpec) -> None:
    line = {**GOOD, "prompt_type": "clarification", "previous_response": ["pass gate"], "clarification": "no"}
    [case] = read_test_file(_write(tmp_path, line), toy_spec)
    expected = build_prompt(
        toy_spec, {"buoys": 1}, "cross the gate", kind="clarification", clarification=Clarification(["pass gate"], "no")
    )
    assert case_to_prompt(toy_spec, case) == expected
    assert "Current knowledge: 1 of 2 buoys found.\n" in expected


def test_failure_case_prompt(tmp_path: Path, toy_spec: VehicleSpec) -> None:
    line = {**GOOD, "prompt_type": "failure", "failure": {"task": "find buoy", "events": ["It failed."]}}
    [case] = read_test_file(_write(tmp_path, line), toy_spec)
    assert "Failure context: Task 'find buoy' failed.\nIt failed.\nRemaining tasks were: none." in case_to_prompt(
        toy_spec, case
    )


BAD: list[tuple[Any, str]] = [
    ("{not json", r"cases\.jsonl:1: invalid JSON: .* \(column 2\)"),
    (["a", "list"], r"cases\.jsonl:1: a case must be a JSON object, got array"),
    ({**GOOD, "comand": "x"}, r"cases\.jsonl:1: unknown key 'comand' \(known: command, memory"),
    ({"expected": ["skip"]}, r"cases\.jsonl:1: command: missing required key"),
    ({"command": "go"}, r"cases\.jsonl:1: expected: missing required key"),
    ({**GOOD, "command": 3}, r"cases\.jsonl:1: command: must be a string, got number"),
    ({**GOOD, "command": "  "}, r"cases\.jsonl:1: command: must not be empty"),
    ({**GOOD, "expected": []}, r"cases\.jsonl:1: expected: must be a non-empty array of tags, got array"),
    ({**GOOD, "expected": "skip"}, r"cases\.jsonl:1: expected: must be a non-empty array of tags, got string"),
    ({**GOOD, "expected": ["skip", 1]}, r"cases\.jsonl:1: expected\.1: a tag must be a string, got number"),
    ({**GOOD, "expected": ["pass thru"]}, r"cases\.jsonl:1: expected\.0: unknown tag 'pass thru' \(known: find buoy"),
    ({**GOOD, "memory": []}, r"cases\.jsonl:1: memory: must be an object of field to value, got array"),
    ({**GOOD, "memory": {"bouys": 1}}, r"cases\.jsonl:1: memory\.bouys: unknown memory field \(known: buoys, lights\)"),
    ({**GOOD, "memory": {"buoys": "one"}}, r"cases\.jsonl:1: memory\.buoys: value of 'buoys' must be int, got str"),
    ({**GOOD, "memory": {"buoys": 3}}, r"cases\.jsonl:1: memory\.buoys: value of 'buoys' is 3, above maximum 2"),
    ({**GOOD, "prompt_type": "reflection"}, r"cases\.jsonl:1: prompt_type: 'reflection' is not one of classic"),
    (
        {**GOOD, "prompt_type": "clarification", "previous_response": ["skip"]},
        r"cases\.jsonl:1: clarification: missing, required by prompt_type 'clarification'",
    ),
    ({**GOOD, "clarification": "yes"}, r"cases\.jsonl:1: clarification: not used by prompt_type 'classic'"),
    (
        {**GOOD, "prompt_type": "repeat", "previous_response": ["nope"], "repeat": "yes"},
        r"cases\.jsonl:1: previous_response\.0: unknown tag 'nope'",
    ),
    (
        {**GOOD, "prompt_type": "repeat", "previous_response": ["skip"]},
        r"cases\.jsonl:1: repeat: missing, required by prompt_type 'repeat'",
    ),
    ({**GOOD, "prompt_type": "failure"}, r"cases\.jsonl:1: failure: missing, required by prompt_type 'failure'"),
    (
        {**GOOD, "prompt_type": "failure", "failure": "it broke"},
        r"cases\.jsonl:1: failure: must be an object with task, events, remaining, got string",
    ),
    (
        {**GOOD, "prompt_type": "failure", "failure": {"task": "find buoy", "events": [], "why": "x"}},
        r"cases\.jsonl:1: failure\.why: unknown key \(known: task, events, remaining\)",
    ),
    ({**GOOD, "prompt_type": "failure", "failure": {"events": []}}, r"cases\.jsonl:1: failure\.task: missing"),
    (
        {**GOOD, "prompt_type": "failure", "failure": {"task": 1, "events": []}},
        r"cases\.jsonl:1: failure\.task: must be a tag string, got number",
    ),
    (
        {**GOOD, "prompt_type": "failure", "failure": {"task": "fly", "events": []}},
        r"cases\.jsonl:1: failure\.task: unknown tag 'fly'",
    ),
    (
        {**GOOD, "prompt_type": "failure", "failure": {"task": "find buoy", "events": "one"}},
        r"cases\.jsonl:1: failure\.events: must be an array of sentences",
    ),
    (
        {**GOOD, "prompt_type": "failure", "failure": {"task": "find buoy", "events": [], "remaining": "x"}},
        r"cases\.jsonl:1: failure\.remaining: must be an array of tags, got string",
    ),
    (
        {**GOOD, "prompt_type": "failure", "failure": {"task": "find buoy", "events": [], "remaining": ["up"]}},
        r"cases\.jsonl:1: failure\.remaining\.0: unknown tag 'up'",
    ),
]


@pytest.mark.parametrize(("line", "message"), BAD, ids=[m.split(": ", 1)[1][:40] for _, m in BAD])
def test_bad_case_is_one_clear_error(tmp_path: Path, toy_spec: VehicleSpec, line: Any, message: str) -> None:
    path = _write(tmp_path, line)
    with pytest.raises(DatasetError, match=message) as info:
        read_test_file(path, toy_spec)
    assert "\n" not in str(info.value)


def test_error_names_the_line_number(tmp_path: Path, toy_spec: VehicleSpec) -> None:
    path = _write(tmp_path, GOOD, "", {**GOOD, "expected": ["nope"]})
    with pytest.raises(DatasetError, match=r"cases\.jsonl:3: expected\.0: unknown tag 'nope'"):
        read_test_file(path, toy_spec)


def test_missing_file(tmp_path: Path, toy_spec: VehicleSpec) -> None:
    with pytest.raises(DatasetError, match=r"nothing\.jsonl: test file not found"):
        read_test_file(tmp_path / "nothing.jsonl", toy_spec)


def test_undecodable_file(tmp_path: Path, toy_spec: VehicleSpec) -> None:
    path = tmp_path / "latin.jsonl"
    path.write_bytes(b'{"command": "caf\xe9"}\n')
    with pytest.raises(DatasetError, match=r"latin\.jsonl:1: test file is not UTF-8 text \(byte 0xe9 at column 17\)"):
        read_test_file(path, toy_spec)
