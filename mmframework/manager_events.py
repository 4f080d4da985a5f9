"""Manager events: what the manager did, as plugins observe it and the session log stores it."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Literal, get_args

EventKind = Literal[
    "command",
    "plan",
    "clarify",
    "repeat",
    "rephrase",
    "confirm",
    "confirmed_plan_kept",
    "skip",
    "stop",
    "task_start",
    "task_result",
    "failure",
    "replan",
    "give_up",
    "unknown_outcome",
    "resume",
    "link_lost",
    "link_back",
    "error",
]
"""Every kind of step the manager records; ``MissionManager.emit`` takes no other (mypy checks the callers)."""

EVENT_KINDS: tuple[EventKind, ...] = get_args(EventKind)


@dataclass(frozen=True)
class ManagerEvent:
    """One manager step.

    Attributes:
        kind: one of ``EVENT_KINDS`` (a session log written by an older version may hold others).
        data: JSON-serialisable details.
        time: wall-clock seconds since the epoch.
    """

    kind: str
    data: dict[str, Any] = field(default_factory=dict)
    time: float = field(default_factory=time.time)

    def to_dict(self) -> dict[str, Any]:
        """The JSON form written to the session log."""
        return {"kind": self.kind, "time": self.time, **self.data}
