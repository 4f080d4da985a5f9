"""External test files: JSONL, one case per line (format: docs/test-file-format.md).

Plugins' ``build_extra_examples`` cases use the same format and the same checks.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

from mmframework.catalogue import as_vehicle
from mmframework.errors import DatasetError, quote, shorten
from mmframework.fileio import parse_json, read_input_text
from mmframework.memory import MissionMemory
from mmframework.prompts import PROMPT_KINDS, Clarification, FailureContext, PromptKind, RepeatAnswer, build_prompt
from mmframework.spec.values import check_memory_value

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.spec.models import VehicleSpec

CASE_KEYS = ("command", "memory", "expected", "prompt_type", "previous_response", "clarification", "failure", "repeat")
_REQUIRED_BY_TYPE: dict[str, tuple[str, ...]] = {
    "classic": (),
    "clarification": ("previous_response", "clarification"),
    "failure": ("failure",),
    "repeat": ("previous_response", "repeat"),
}
_FAILURE_KEYS = ("task", "events", "remaining")


@dataclass(frozen=True)
class Case:
    """One test case: a command in a memory state, and the plan expected for it.

    Attributes:
        command: the operator's request.
        memory: the fields the case sets; the others keep their defaults.
        expected: the expected plan, as tags.
        prompt_type: ``classic``, ``clarification``, ``failure`` or ``repeat``.
        previous_response: clarification and repeat cases: the previous plan.
        clarification: clarification cases: the operator's text.
        failure: failure cases: the failed task, the events and the remaining tasks.
        repeat: repeat cases: the operator's answer to "repeat mission?".
    """

    command: str
    expected: tuple[str, ...]
    memory: Mapping[str, Any] = field(default_factory=dict)
    prompt_type: PromptKind = "classic"
    previous_response: tuple[str, ...] | None = None
    clarification: str | None = None
    failure: FailureContext | None = None
    repeat: str | None = None


def read_test_file(path: Path | str, vehicle: Vehicle | VehicleSpec) -> list[Case]:
    """Read and check an external test file; blank lines are skipped.

    Args:
        path: the JSONL file.
        vehicle: the vehicle the cases are checked against (memory fields, tags with its plugin's operations);
            a bare spec knows its own tags only.

    Raises:
        DatasetError: one line naming the file, the line and the field, e.g.
            ``cases.jsonl:3: expected.1: unknown tag 'pass thru' (known: ...)``.
    """
    path = Path(path)
    text = read_input_text(path, "test file", error=DatasetError)
    spec = as_vehicle(vehicle).spec
    tags = known_tags(vehicle)
    cases = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        where = f"{path}:{number}"
        data = parse_json(line, str(path), "test file", line=number, error=DatasetError)
        cases.append(parse_case(data, spec, where=where, tags=tags))
    return cases


def known_tags(vehicle: Vehicle | VehicleSpec) -> list[str] | None:
    """Tags a case may name (``Vehicle.tags``); None for a bare spec that takes its operations from a plugin."""
    vehicle = as_vehicle(vehicle)
    if not vehicle.has_plugins and vehicle.spec.operations_source is not None:
        return None
    return list(vehicle.tags())


def parse_case(data: Any, spec: VehicleSpec, *, where: str, tags: Sequence[str] | None = None) -> Case:
    """Check one decoded case and turn it into a ``Case``.

    Args:
        data: the decoded JSON value.
        spec: the vehicle spec.
        where: the case's location for messages (``file:line`` or ``build_extra_examples: case 3``).
        tags: the tags a plan may name; None skips the tag check.

    Raises:
        DatasetError: ``<where>: <field>: <reason>``.
    """
    if not isinstance(data, dict):
        raise DatasetError(f"{where}: a case must be a JSON object, got {_kind(data)}")
    for key in data:
        if key not in CASE_KEYS:
            raise DatasetError(f"{where}: unknown key {quote(key)} (known: {', '.join(CASE_KEYS)})")
    for key in ("command", "expected"):
        if key not in data:
            raise DatasetError(f"{where}: {key}: missing required key")
    command = _text(data["command"], where, "command")
    expected = _plan(data["expected"], where, "expected", tags)
    prompt_type = data.get("prompt_type", "classic")
    if prompt_type not in PROMPT_KINDS:
        raise DatasetError(f"{where}: prompt_type: {quote(prompt_type)} is not one of {', '.join(PROMPT_KINDS)}")
    kind = cast("PromptKind", prompt_type)
    required = _REQUIRED_BY_TYPE[kind]
    for key in ("previous_response", "clarification", "failure", "repeat"):
        if key in required and key not in data:
            raise DatasetError(f"{where}: {key}: missing, required by prompt_type {kind!r}")
        if key in data and key not in required:
            raise DatasetError(f"{where}: {key}: not used by prompt_type {kind!r}")
    previous = (
        _plan(data["previous_response"], where, "previous_response", tags) if "previous_response" in data else None
    )
    return Case(
        command=command,
        expected=expected,
        memory=_memory(data.get("memory", {}), spec, where),
        prompt_type=kind,
        previous_response=previous,
        clarification=_text(data["clarification"], where, "clarification") if "clarification" in data else None,
        failure=_failure(data["failure"], where, tags) if "failure" in data else None,
        repeat=_text(data["repeat"], where, "repeat") if "repeat" in data else None,
    )


def case_to_prompt(vehicle: Vehicle | VehicleSpec, case: Case, *, filtering: bool | None = None) -> str:
    """The prompt the manager would build for ``case`` (through ``build_prompt``).

    Args:
        vehicle: the vehicle (context hook, operations); a bare spec uses no plugin.
        case: the test case.
        filtering: override of ``spec.keyword_filters.enabled``.
    """
    clarification = repeat = None
    if case.prompt_type == "clarification":
        clarification = Clarification(case.previous_response or (), case.clarification or "")
    if case.prompt_type == "repeat":
        repeat = RepeatAnswer(case.previous_response or (), case.repeat or "")
    spec = as_vehicle(vehicle).spec
    return build_prompt(
        vehicle,
        MissionMemory(spec, case.memory),
        case.command,
        kind=case.prompt_type,
        clarification=clarification,
        failure=case.failure,
        repeat=repeat,
        filtering=filtering,
    )


def _kind(value: Any) -> str:
    names = {dict: "object", list: "array", str: "string", bool: "boolean", int: "number", float: "number"}
    return "null" if value is None else names.get(type(value), type(value).__name__)


def _text(value: Any, where: str, key: str) -> str:
    if not isinstance(value, str):
        raise DatasetError(f"{where}: {key}: must be a string, got {_kind(value)}")
    if not value.strip():
        raise DatasetError(f"{where}: {key}: must not be empty")
    return value


def _plan(value: Any, where: str, key: str, tags: Sequence[str] | None) -> tuple[str, ...]:
    if not isinstance(value, list) or not value:
        raise DatasetError(f"{where}: {key}: must be a non-empty array of tags, got {_kind(value)}")
    for i, tag in enumerate(value):
        if not isinstance(tag, str):
            raise DatasetError(f"{where}: {key}.{i}: a tag must be a string, got {_kind(tag)}")
        if tags is not None and tag not in tags:
            raise DatasetError(f"{where}: {key}.{i}: unknown tag {quote(tag)} (known: {', '.join(tags)})")
    return tuple(value)


def _memory(value: Any, spec: VehicleSpec, where: str) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise DatasetError(f"{where}: memory: must be an object of field to value, got {_kind(value)}")
    names = [f.name for f in spec.memory]
    for name, item in value.items():
        if name not in names:
            raise DatasetError(
                f"{where}: memory.{shorten(name)}: unknown memory field (known: {', '.join(names) or 'none'})"
            )
        try:
            check_memory_value(spec.memory_field(name), item, where="value")
        except ValueError as exc:
            raise DatasetError(f"{where}: memory.{name}: {exc}") from None
    return dict(value)


def _failure(value: Any, where: str, tags: Sequence[str] | None) -> FailureContext:
    if not isinstance(value, dict):
        raise DatasetError(f"{where}: failure: must be an object with task, events, remaining, got {_kind(value)}")
    for key in value:
        if key not in _FAILURE_KEYS:
            raise DatasetError(f"{where}: failure.{key}: unknown key (known: {', '.join(_FAILURE_KEYS)})")
    for key in ("task", "events"):
        if key not in value:
            raise DatasetError(f"{where}: failure.{key}: missing required key")
    task = value["task"]
    if not isinstance(task, str):
        raise DatasetError(f"{where}: failure.task: must be a tag string, got {_kind(task)}")
    if tags is not None and task not in tags:
        raise DatasetError(f"{where}: failure.task: unknown tag {quote(task)} (known: {', '.join(tags)})")
    events = value["events"]
    if not isinstance(events, list) or not all(isinstance(e, str) for e in events):
        raise DatasetError(f"{where}: failure.events: must be an array of sentences")
    remaining = value.get("remaining", [])
    if not isinstance(remaining, list):
        raise DatasetError(f"{where}: failure.remaining: must be an array of tags, got {_kind(remaining)}")
    remaining_tags = _plan(remaining, where, "failure.remaining", tags) if remaining else ()
    return FailureContext(task, events, remaining_tags)
