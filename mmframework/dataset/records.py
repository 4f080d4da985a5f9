"""A dataset record: one prompt, its target and what it was built from; canonical JSON lines."""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

from mmframework.prompts import FailureContext

RecordType = Literal["classic", "clarification", "failure", "repeat", "self_reflection"]
SELF_REFLECTION: RecordType = "self_reflection"


@dataclass(frozen=True)
class Record:
    """One training or test example.

    Attributes:
        prompt: the full prompt text, as the manager would build it.
        target: the expected output: a plan string (``"find yellow buoy, pass through"``) or, for
            self-reflection records, the answer ``"1.0"``, ``"0.5"`` or ``"0.0"``.
        prompt_type: ``classic``, ``clarification``, ``failure``, ``repeat`` or ``self_reflection``.
        batch_id: the batch (examples sharing one expected plan) the record belongs to; plugin cases
            have ``extra:<batch id>``, or ``extra`` when no batch expects their plan.
        command: the operator's request in the prompt.
        memory: the full memory state behind the context, every field included.
        context_dependent: whether the request has plans that differ by memory.
        previous_response: clarification and repeat records: the previous plan; failure records: the
            plan that failed, when known.
        clarification: clarification records: the operator's text.
        failure: failure records: the failed task, the events and the remaining tasks.
        repeat: repeat records: the operator's answer to "repeat mission?".
        reflected_plan: self-reflection records: the plan being judged.
    """

    prompt: str
    target: str
    prompt_type: RecordType
    batch_id: str
    command: str
    memory: Mapping[str, Any]
    context_dependent: bool
    previous_response: tuple[str, ...] | None = None
    clarification: str | None = None
    failure: FailureContext | None = None
    repeat: str | None = None
    reflected_plan: tuple[str, ...] | None = field(default=None)

    def to_dict(self) -> dict[str, Any]:
        """The JSON form: the fields above, leaving out the ones that do not apply."""
        data: dict[str, Any] = {
            "prompt": self.prompt,
            "target": self.target,
            "prompt_type": self.prompt_type,
            "batch_id": self.batch_id,
            "command": self.command,
            "memory": dict(self.memory),
            "context_dependent": self.context_dependent,
        }
        if self.previous_response is not None:
            data["previous_response"] = list(self.previous_response)
        if self.clarification is not None:
            data["clarification"] = self.clarification
        if self.failure is not None:
            data["failure"] = {
                "task": self.failure.task,
                "events": list(self.failure.events),
                "remaining": list(self.failure.remaining),
            }
        if self.repeat is not None:
            data["repeat"] = self.repeat
        if self.reflected_plan is not None:
            data["reflected_plan"] = list(self.reflected_plan)
        return data

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Record:
        """Read back a record written by ``to_dict`` (a ``train.jsonl`` line)."""
        failure = data.get("failure")
        return cls(
            prompt=data["prompt"],
            target=data["target"],
            prompt_type=data["prompt_type"],
            batch_id=data["batch_id"],
            command=data["command"],
            memory=dict(data["memory"]),
            context_dependent=bool(data["context_dependent"]),
            previous_response=_tags(data.get("previous_response")),
            clarification=data.get("clarification"),
            failure=None
            if failure is None
            else FailureContext(failure["task"], failure["events"], failure.get("remaining", [])),
            repeat=data.get("repeat"),
            reflected_plan=_tags(data.get("reflected_plan")),
        )


def _tags(value: Any) -> tuple[str, ...] | None:
    return None if value is None else tuple(value)


def to_json_line(record: Record) -> str:
    """One canonical JSON line: sorted keys, UTF-8 text, no trailing spaces."""
    return json.dumps(record.to_dict(), sort_keys=True, ensure_ascii=False)


def to_jsonl(records: Iterable[Record]) -> str:
    """The canonical JSONL text of ``records`` (one line each, newline-terminated)."""
    return "".join(to_json_line(r) + "\n" for r in records)
