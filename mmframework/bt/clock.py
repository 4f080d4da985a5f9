"""Mission clocks: the time behaviours and timeouts see, simulated or wall time."""

from __future__ import annotations

import time


class SimulatedClock:
    """Mission time that moves only when the executor advances it, so a fast simulator never sleeps.

    Args:
        start: mission time at creation, in seconds.
    """

    def __init__(self, start: float = 0.0) -> None:
        self._now = start

    def now(self) -> float:
        """Seconds of mission time."""
        return self._now

    def advance(self, seconds: float) -> None:
        """Move mission time forward (never backward)."""
        if seconds < 0:
            msg = f"cannot move the mission clock back by {-seconds} s"
            raise ValueError(msg)
        self._now += seconds


class WallClock:
    """Mission time as seconds since creation on the monotonic wall clock (for real vehicles)."""

    def __init__(self) -> None:
        self._start = time.monotonic()

    def now(self) -> float:
        """Seconds since the clock was made."""
        return time.monotonic() - self._start
