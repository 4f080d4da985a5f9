"""Task events: behaviour log lines, node status changes and memory changes, as ``MissionEvent``s.

They reuse the bag layer's ``MissionEvent`` so that a task run in the simulator and a mission read from a
ROS bag give the manager the same kind of event. The topic tells the kinds apart: log lines go on
``/rosout`` like ROS logs; status and memory changes are DEBUG events on ``/bt/status`` and ``/bt/memory``.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

from mmframework.logs.levels import level_rank, normalize_level
from mmframework.logs.mission_events import MissionEvent

if TYPE_CHECKING:
    from .task_result import TaskResult

LOG_TOPIC = "/rosout"
STATUS_TOPIC = "/bt/status"
MEMORY_TOPIC = "/bt/memory"

_SAID = {
    "SUCCESS": "succeeded",
    "FAILURE": "failed",
    "ABORTED": "was aborted",
    "RUNNING": "started",
    "UNKNOWN": "may still be running on the vehicle",
}
"""How a task or a mission's status is told in a sentence: the one table the failure context and the bag
reports (`mmf ingest-bag`) share."""


def seconds_to_ns(seconds: float) -> int:
    """Mission seconds as the integer nanoseconds ``MissionEvent`` stores."""
    return round(seconds * 1_000_000_000)


def log_event(seconds: float, level: str, node: str, text: str) -> MissionEvent:
    """A line a behaviour emitted through ``LeafContext.emit``."""
    return MissionEvent(seconds_to_ns(seconds), normalize_level(level), node, text, LOG_TOPIC)


def status_event(seconds: float, node: str, old: str, new: str) -> MissionEvent:
    """A node's status change, text ``"RUNNING -> SUCCESS"``."""
    return MissionEvent(seconds_to_ns(seconds), "DEBUG", node, f"{old} -> {new}", STATUS_TOPIC)


def memory_event(seconds: float, field: str, old: object, new: object) -> MissionEvent:
    """A memory field a behaviour changed, text ``"yellow_buoys: 0 -> 1"``."""
    return MissionEvent(seconds_to_ns(seconds), "DEBUG", field, f"{field}: {old!r} -> {new!r}", MEMORY_TOPIC)


def is_status_change(event: MissionEvent) -> bool:
    """True for the status-change events the executor records."""
    return event.topic == STATUS_TOPIC


def status_change(event: MissionEvent) -> tuple[str, str]:
    """The ``(old, new)`` statuses of a status-change event."""
    old, _, new = event.text.partition(" -> ")
    return old, new


def log_lines(events: Iterable[MissionEvent]) -> list[MissionEvent]:
    """Only the lines behaviours emitted, in order."""
    return [e for e in events if e.topic == LOG_TOPIC]


def said(status: str) -> str:
    """The verb phrase for a task or mission status: ``"Task 'x' {said('FAILURE')}."`` reads "failed"."""
    return _SAID.get(status, f"reported {status}")


def events_as_sentences(result: TaskResult, *, min_level: str = "INFO") -> list[str]:
    """The task told in natural language, for the failure context of the next prompt.

    ``Task 'pass through' started.``, then every behaviour line at or above ``min_level`` in order, then
    (for a failed task) which step failed last, then ``Task 'pass through' failed.``.

    Args:
        result: the task's result.
        min_level: least severe behaviour line kept.
    """
    threshold = level_rank(min_level)
    sentences = [f"Task '{result.tag}' started."]
    for event in log_lines(result.events):
        if level_rank(event.level) >= threshold and (text := event.to_sentence()):
            sentences.append(text)
    if result.status == "FAILURE" and (step := result.failed_step) is not None:
        sentences.append(f"Step '{step}' failed.")
    sentences.append(f"Task '{result.tag}' {said(result.status)}.")
    return sentences


__all__ = [
    "LOG_TOPIC",
    "MEMORY_TOPIC",
    "STATUS_TOPIC",
    "events_as_sentences",
    "is_status_change",
    "log_event",
    "log_lines",
    "memory_event",
    "said",
    "seconds_to_ns",
    "status_change",
    "status_event",
]
