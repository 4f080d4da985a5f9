"""What one run of one operation did (``TaskResult``), apart from the executor that makes it.

Kept in its own module so that the event helpers, the manager and the ROS link name a task's result without
importing py_trees and the executor.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

if TYPE_CHECKING:
    from mmframework.logs.mission_events import MissionEvent

TaskStatus = Literal["SUCCESS", "FAILURE", "ABORTED", "UNKNOWN"]
"""UNKNOWN only over a link: the link gave up on the task and the vehicle did not confirm it dropped it."""


@dataclass(frozen=True)
class TaskResult:
    """What one run of one operation did.

    Attributes:
        tag: the operation tag, e.g. ``"pass through"``.
        status: ``SUCCESS``, ``FAILURE`` or ``ABORTED`` (stopped by ``should_stop`` before a tick); over a link,
            ``UNKNOWN`` when the task may still run on the vehicle (the manager asks before it re-plans).
        events: status changes, behaviour log lines and memory changes, in the order they happened, stamped
            with mission time (``MissionEvent.time_ns``); see ``mmframework.bt.task_events`` for the topics.
        ticks: how many times the tree was ticked.
        started: mission time of the first tick, in seconds.
        finished: mission time when the task ended (one tick period after its last tick), in seconds.
        memory_changes: field to ``(value before the task, value after)`` for each field the task changed.
        params: the operation parameters the task ran with (defaults merged with the given ones).
        reason: why the task did not succeed, in a few words (empty on SUCCESS).
        failed_step: on FAILURE, the node whose failure ended the task: the last leaf that failed in the final
            tick, else the last node below the root that did (a timeout decorator); None otherwise.
    """

    tag: str
    status: TaskStatus
    events: tuple[MissionEvent, ...]
    ticks: int
    started: float
    finished: float
    memory_changes: dict[str, tuple[Any, Any]] = field(default_factory=dict)
    params: dict[str, Any] = field(default_factory=dict)
    reason: str = ""
    failed_step: str | None = None

    @property
    def succeeded(self) -> bool:
        """True when the task ended in SUCCESS."""
        return self.status == "SUCCESS"

    def to_dict(self) -> dict[str, Any]:
        """A JSON-serialisable form, for session logs."""
        return {
            "tag": self.tag,
            "status": self.status,
            "ticks": self.ticks,
            "started": self.started,
            "finished": self.finished,
            "reason": self.reason,
            "failed_step": self.failed_step,
            "params": dict(self.params),
            "memory_changes": {k: list(v) for k, v in self.memory_changes.items()},
            "events": [e.to_dict() for e in self.events],
        }


__all__ = ["TaskResult", "TaskStatus"]
