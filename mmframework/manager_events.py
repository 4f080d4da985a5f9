"""Manager events: what the manager did, as plugins observe it and the session log stores it."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class ManagerEvent:
    """One manager step.

    Attributes:
        kind: e.g. "command", "prompt", "plan", "confidence", "clarify", "task_start", "task_result".
        data: JSON-serialisable details.
        time: wall-clock seconds since the epoch.
    """

    kind: str
    data: dict[str, Any] = field(default_factory=dict)
    time: float = field(default_factory=time.time)

    def to_dict(self) -> dict[str, Any]:
        """The JSON form written to the session log."""
        return {"kind": self.kind, "time": self.time, **self.data}
