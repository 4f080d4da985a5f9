"""The append-only session log: one JSON object per line, flushed and synced after every step."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from mmframework.manager_events import ManagerEvent


class SessionLog:
    """Appends manager events to a JSONL file; a kill loses at most the line being written."""

    def __init__(self, path: Path) -> None:
        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        self._handle = path.open("a", encoding="utf-8")

    def write(self, event: ManagerEvent) -> None:
        """Append one event."""
        self._handle.write(json.dumps(event.to_dict(), sort_keys=True, default=str) + "\n")
        self._handle.flush()
        os.fsync(self._handle.fileno())

    def close(self) -> None:
        """Close the file (idempotent)."""
        if not self._handle.closed:
            self._handle.close()


def read_session_log(path: Path) -> list[dict[str, Any]]:
    """Every complete line of a session log (a torn last line from a kill is skipped)."""
    from mmframework.fileio import read_input_text

    events = []
    for line in read_input_text(path, "session log").splitlines():
        try:
            event = json.loads(line)
        except (json.JSONDecodeError, RecursionError):
            continue
        if isinstance(event, dict):  # a line that is JSON but no event is as unreadable as a torn one
            events.append(event)
    return events
