"""The lines of a running `mmf send`, each stamped with the wall time it arrived (read on a thread of its own).

A trial judges what the vehicle did after the manager reported: the report's time must be when the manager
printed it, not when the trial got round to reading it (it may be busy restarting a vehicle meanwhile).
"""

from __future__ import annotations

import subprocess
import threading
import time
from pathlib import Path


class ManagerOutput:
    """Reads ``proc``'s stdout as it comes; ``sent_at`` is the '== TAG' line, ``reported`` the '-> STATE' one."""

    def __init__(self, proc: subprocess.Popen[str]) -> None:
        self.proc = proc
        self.lines: list[tuple[float, str]] = []
        self._changed = threading.Condition()
        self._thread = threading.Thread(target=self._read, daemon=True)
        self._thread.start()

    def _read(self) -> None:
        assert self.proc.stdout is not None
        for line in self.proc.stdout:
            with self._changed:
                self.lines.append((time.time(), line.rstrip()))
                self._changed.notify_all()
        with self._changed:
            self.lines.append((time.time(), ""))  # end of output
            self._changed.notify_all()

    def wait_for(self, prefix: str, timeout: float = 120) -> float:
        """The time of the first line starting (after indentation) with ``prefix``."""
        deadline = time.monotonic() + timeout
        with self._changed:
            while True:
                for stamp, line in self.lines:
                    if line.strip().startswith(prefix):
                        return stamp
                left = deadline - time.monotonic()
                if left <= 0 or not self._thread.is_alive():
                    raise AssertionError(f"no {prefix!r} line: {[line for _, line in self.lines]}")
                self._changed.wait(left)

    def report(self) -> tuple[float, str, str]:
        """When the manager reported, the state and the reason (``-> STATE, ... (reason)``)."""
        stamp = self.wait_for("-> ")
        text = next(line.strip() for t, line in self.lines if t == stamp and line.strip().startswith("-> "))[3:]
        return stamp, text.split(" ")[0].rstrip(","), text.partition(" (")[2].removesuffix(")")

    def finish(self, log: Path) -> None:
        """Wait for the process and its output, then write the output to ``log``."""
        self.proc.wait(120)
        self._thread.join(30)
        if self.proc.stdout is not None:
            self.proc.stdout.close()
        log.write_text("\n".join(line for _, line in self.lines) + "\n")
