"""Turn mission events into the natural-language failure context of the thesis (6.5)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from mmframework.logs.levels import level_rank

if TYPE_CHECKING:
    from collections.abc import Iterable, Sequence

    from mmframework.logs.events import MissionEvent


def events_to_sentences(events: Iterable[MissionEvent], min_level: str = "INFO") -> list[str]:
    """Return one sentence per event at or above ``min_level``, in the given order.

    Args:
        events: Events, normally ``IngestResult.events``.
        min_level: Least severe level kept (DEBUG, INFO, WARN, ERROR, FATAL).

    Returns:
        Non-empty sentences; events whose text is blank are skipped.

    Raises:
        ValueError: ``min_level`` is not a known level.
    """
    threshold = level_rank(min_level)
    sentences: list[str] = []
    for event in events:
        if level_rank(event.level) < threshold:
            continue
        if sentence := event.to_sentence():
            sentences.append(sentence)
    return sentences


def format_events(events: Iterable[MissionEvent], sep: str = " | ", min_level: str = "INFO") -> str:
    """Join the event sentences with ``sep``, as in ``Mission 1 started. | ...``."""
    return sep.join(events_to_sentences(events, min_level=min_level))


def build_failure_context(
    mission: str,
    events: Iterable[MissionEvent],
    remaining: Sequence[str] = (),
    min_level: str = "INFO",
) -> str:
    """Return the full three-line failure context of the thesis example.

    Args:
        mission: Tag of the mission that failed.
        events: Events logged while it ran.
        remaining: Tags of the missions still queued.
        min_level: Least severe level kept.

    Returns:
        ``Failure context: Mission '<tag>' failed.`` then the joined events,
        then ``Remaining missions were: ...`` (``none`` when the queue is empty).
    """
    queue = ", ".join(remaining) if remaining else "none"
    return "\n".join(
        (
            f"Failure context: Mission '{mission}' failed.",
            format_events(events, min_level=min_level),
            f"Remaining missions were: {queue}.",
        )
    )
