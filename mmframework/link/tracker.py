"""The mission in flight on a link, and the wait that never calls a mission failed while it may still run.

A transport's callbacks (rospy's threads) record what arrived for the mission under one lock: RUNNING, a final
state, log lines, objects. ``MissionTracker.wait`` polls that record from the manager's thread and decides
how the mission ended. The at-most-once rule lives here, once for every transport:

- a start that does not begin within ``timeouts.start_s`` is given up: the transport tells the vehicle to
  drop it (a cancel by id, an actionlib cancel, or the stop message), and the mission is FAILURE only when
  the vehicle then reports a final state for it (it dropped, refused or aborted it) within ``cancel_s``;
- a lost link (heartbeat silence) gives up the same way, but waits for nothing: the link is gone;
- otherwise the outcome is UNKNOWN: the mission may still run, and the manager asks the operator.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from mmframework.logs.mission_events import MissionEvent

from .protocol import FinalState, MissionOutcome, MissionStart
from .spec import TimeoutsSection

POLL_S = 0.005
LOG_GRACE_S = 0.15
"""After the final status, how long log lines of the mission may still arrive (they travel on another topic)."""
RUNNING_SKEW_S = 0.5
"""How much earlier than its RUNNING status a mission's first log line may arrive (another topic, another queue)."""


@dataclass
class MissionRecord:
    """What arrived for one mission so far (written by the transport's callbacks under the tracker's lock)."""

    start: MissionStart
    running_at: float | None = None
    final: tuple[FinalState, str] | None = None
    final_at: float | None = None
    events: list[tuple[float, MissionEvent]] = field(default_factory=list)  # (monotonic arrival, event)
    objects: dict[str, Any] = field(default_factory=dict)


class MissionTracker:
    """The mission in flight and the notes for the operator, shared by a transport's threads.

    Args:
        timeouts: the link file's timeouts.
    """

    def __init__(self, timeouts: TimeoutsSection) -> None:
        self.timeouts = timeouts
        self.lock = threading.Lock()
        self.current: MissionRecord | None = None
        self._notes: list[str] = []

    def begin(self, start: MissionStart) -> MissionRecord:
        """Track ``start`` as the mission in flight."""
        record = MissionRecord(start)
        with self.lock:
            self.current = record
        return record

    def note(self, text: str) -> None:
        """Something the operator should know (callers may hold the lock: notes have their own list)."""
        self._notes.append(text)

    def notes(self) -> list[str]:
        """Notes since the last call."""
        with self.lock:
            notes, self._notes = self._notes, []
        return notes

    # ------------------------------------------------------------------ written by callbacks, under ``lock``

    def add_event(self, record: MissionRecord, event: MissionEvent) -> None:
        """A log line or feedback that arrived while ``record`` was in flight."""
        record.events.append((time.monotonic(), event))

    @staticmethod
    def mark(record: MissionRecord, state: FinalState | None, reason: str = "") -> None:
        """Record RUNNING (``state`` None) or a final state; the first final state counts."""
        now = time.monotonic()
        if state is None:
            record.running_at = record.running_at or now
        elif record.final is None:
            record.final, record.final_at = (state, reason), now

    # ------------------------------------------------------------------ the manager's thread

    def wait(
        self,
        start: MissionStart,
        should_stop: Callable[[], bool],
        *,
        stop: Callable[[str], None],
        give_up: Callable[[], str],
        lost: Callable[[float], str | None],
    ) -> MissionOutcome:
        """Poll until ``start``'s outcome is known, or known to be unknown.

        Args:
            start: the mission sent.
            should_stop: the operator asks to stop; ``stop`` is then called once.
            stop: sends the stop message.
            give_up: tells the vehicle to drop ``start``; returns what it sent, for the reason (``cancel sent``).
            lost: why the link counts as lost now (given the monotonic time it was sent), or None.
        """
        timeouts = self.timeouts
        stop_sent = False
        gave_up_at: float | None = None
        why = sent = ""
        while True:
            now = time.monotonic()
            with self.lock:
                record = self.current
                assert record is not None and record.start is start
                final, final_at, running_at = record.final, record.final_at, record.running_at
            if final is not None and final_at is not None:
                if now - final_at >= LOG_GRACE_S or running_at is None:
                    state, reason = final
                    if gave_up_at is not None and state != "SUCCESS":
                        # The vehicle answered for the start given up on: it will not run it.
                        state, reason = "FAILURE", f"{why}; the vehicle dropped it ({reason or final[0]})"
                    return self._outcome(record, state, reason, since=gave_up_at)
            elif gave_up_at is not None:
                if now - gave_up_at > timeouts.cancel_s or lost(start.sent) is not None:
                    reason = f"{why}; it may still run: {sent}, and the vehicle did not confirm it dropped it"
                    return self._outcome(record, "UNKNOWN", reason, since=gave_up_at)
            elif should_stop() and not stop_sent:
                stop("stop requested by the operator")
                stop_sent = True
            elif (lost_reason := lost(start.sent)) is not None:
                sent = give_up()  # the vehicle may still hear it: only the heartbeat may be lost
                reason = f"{lost_reason}; mission '{start.tag}' may still run on the vehicle ({sent}, not confirmed)"
                return self._outcome(record, "UNKNOWN", reason, lost=True, since=now)
            elif running_at is None and now - start.sent > timeouts.start_s:
                why = f"the vehicle did not start mission '{start.tag}' within {timeouts.start_s:.1f} s"
                sent = give_up()
                gave_up_at = now
            time.sleep(POLL_S)

    def _outcome(
        self, record: MissionRecord, state: FinalState, reason: str, *, lost: bool = False, since: float | None = None
    ) -> MissionOutcome:
        with self.lock:
            self.current = None
            # Log lines carry no mission id: while a start waits (a busy vehicle), the lines that arrive are
            # another mission's. Kept: the lines from just before RUNNING on, or, for a start that never began,
            # those after the give-up (the vehicle's answer).
            begun = record.running_at - RUNNING_SKEW_S if record.running_at is not None else since
            kept = [e for arrived, e in record.events if begun is None or arrived >= begun]
            events = sorted(kept, key=lambda e: e.time_ns)
            latency = record.running_at - record.start.sent if record.running_at is not None else None
            return MissionOutcome(state, reason, tuple(events), dict(record.objects), latency, lost)
