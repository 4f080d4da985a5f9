"""What survives a kill: memory, completed tasks and the pending queue, written atomically after each task."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from mmframework.errors import MmfError, shorten
from mmframework.fileio import parse_json, read_input_text, write_text_atomic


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
        """Read a state file written by ``save``."""
        if not path.exists() and not path.is_symlink():
            raise MmfError(f"{path}: no saved session to resume")
        data = parse_json(read_input_text(path, "state file"), str(path), "state file")
        try:
            return cls(
                memory=dict(data["memory"]),
                completed=list(data["completed"]),
                pending=[PendingTask(p["tag"], p["command"], dict(p.get("params", {}))) for p in data["pending"]],
                world=data.get("world"),
            )
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise MmfError(f"{path}: broken state file ({type(exc).__name__}: {shorten(str(exc))})") from None
