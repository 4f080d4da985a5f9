"""What survives a kill: memory, completed tasks and the pending queue, written atomically after each task."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from mmframework.errors import MmfError
from mmframework.fileio import parse_json, read_input_text, write_text_atomic
from mmframework.text import MAX_COMMAND, text_problem


@dataclass
class PendingTask:
    """A queued task and the command it serves."""

    tag: str
    command: str
    params: dict[str, Any] = field(default_factory=dict)


@dataclass
class ManagerState:
    """The manager's durable state."""

    memory: dict[str, Any] = field(default_factory=dict)
    completed: list[str] = field(default_factory=list)
    pending: list[PendingTask] = field(default_factory=list)
    world: dict[str, Any] | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "memory": self.memory,
            "completed": self.completed,
            "world": self.world,
            "pending": [{"tag": p.tag, "command": p.command, "params": p.params} for p in self.pending],
        }

    def save(self, path: Path) -> None:
        """Write atomically: a reader never sees half a state."""
        write_text_atomic(path, json.dumps(self.to_dict(), indent=2, sort_keys=True) + "\n")

    @classmethod
    def load(cls, path: Path) -> ManagerState:
        """Read a state file written by ``save``; a hand-edited one is checked field by field.

        Raises:
            MmfError: one line naming the file and the field, e.g. ``state.json: pending.0.tag: must be text``.
        """
        if not path.exists() and not path.is_symlink():
            raise MmfError(f"{path}: no saved session to resume")
        data = parse_json(read_input_text(path, "state file"), str(path), "state file")  # its strings checked
        return _state_from(data, str(path))


def _state_from(data: Any, where: str) -> ManagerState:
    if not isinstance(data, dict):
        raise MmfError(f"{where}: a state file must hold a JSON object, got {_kind(data)}")
    for key in ("memory", "completed", "pending"):
        if key not in data:
            raise MmfError(f"{where}: {key}: missing (a state file holds memory, completed and pending)")
    memory, completed, pending, world = data["memory"], data["completed"], data["pending"], data.get("world")
    if not isinstance(memory, dict):
        raise MmfError(f"{where}: memory: must be an object of field to value, got {_kind(memory)}")
    if not isinstance(completed, list):
        raise MmfError(f"{where}: completed: must be an array of tags, got {_kind(completed)}")
    for i, tag in enumerate(completed):
        _check_text(tag, f"{where}: completed.{i}", "tag")
    if not isinstance(pending, list):
        raise MmfError(f"{where}: pending: must be an array of queued tasks, got {_kind(pending)}")
    tasks = [_pending_from(item, f"{where}: pending.{i}") for i, item in enumerate(pending)]
    if world is not None and not isinstance(world, dict):
        raise MmfError(f"{where}: world: must be an object or null, got {_kind(world)}")
    return ManagerState(dict(memory), list(completed), tasks, world)


def _pending_from(item: Any, where: str) -> PendingTask:
    if not isinstance(item, dict):
        raise MmfError(f"{where}: must be an object with tag and command, got {_kind(item)}")
    for key in ("tag", "command"):
        if key not in item:
            raise MmfError(f"{where}.{key}: missing (a queued task has tag, command and params)")
    _check_text(item["tag"], f"{where}.tag", "tag")
    _check_text(item["command"], f"{where}.command", "command", limit=MAX_COMMAND)
    params = item.get("params", {})
    if not isinstance(params, dict):
        raise MmfError(f"{where}.params: must be an object, got {_kind(params)}")
    return PendingTask(item["tag"], item["command"], dict(params))


def _check_text(value: Any, where: str, what: str, *, limit: int | None = None) -> None:
    problem = text_problem(value, limit=limit, allow_empty=False)
    if problem is not None:
        raise MmfError(f"{where}: the {what} {problem}")


def _kind(value: Any) -> str:
    names = {dict: "an object", list: "an array", str: "a string", bool: "a boolean", int: "a number"}
    return "null" if value is None else names.get(type(value), "a number" if isinstance(value, float) else "a value")
