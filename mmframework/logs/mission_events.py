"""Plain data produced by bag ingestion; no rosbags dependency."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from mmframework.logs.levels import Level

BagFormat = Literal["ros1", "ros2-mcap", "ros2-sqlite3"]

#: Mission status values the manager emits; other strings are passed through.
MissionStatusValue = Literal["SUCCESS", "FAILURE", "ABORTED", "RUNNING"] | str


@dataclass(frozen=True, slots=True)
class MissionEvent:
    """One log line emitted during a mission.

    Attributes:
        time_ns: Time the line was logged (message stamp, else bag time), in ns.
        level: DEBUG, INFO, WARN, ERROR or FATAL.
        node: Name of the node that logged the line.
        text: The logged text, verbatim.
        topic: Topic it was read from, e.g. ``/rosout``.
    """

    time_ns: int
    level: Level
    node: str
    text: str
    topic: str = "/rosout"

    def to_sentence(self) -> str:
        """Return the text as one sentence for a failure context.

        Whitespace (including newlines, which would break the one-line context)
        is collapsed. No period is added: the thesis example keeps logged lines
        verbatim (``Mission FAILED - target buoy NOT found`` has none).
        """
        return " ".join(self.text.split())

    def to_dict(self) -> dict[str, object]:
        """Return a JSON-serialisable dict."""
        return {
            "time_ns": self.time_ns,
            "level": self.level,
            "node": self.node,
            "text": self.text,
            "topic": self.topic,
        }


@dataclass(frozen=True, slots=True)
class MissionResult:
    """Outcome of one mission as reported on ``/mission_status``.

    Attributes:
        mission: Mission tag, e.g. ``make move black A``.
        status: SUCCESS, FAILURE, ABORTED, RUNNING or another upper-case string.
        time_ns: Time of the status message, in ns.
        reason: Free-text reason, empty when none was given.
        mission_id: Numeric mission id (0 when unknown).
        buoys_found: Colours of the buoys found so far.
    """

    mission: str
    status: MissionStatusValue
    time_ns: int
    reason: str = ""
    mission_id: int = 0
    buoys_found: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, object]:
        """Return a JSON-serialisable dict."""
        return {
            "mission": self.mission,
            "status": self.status,
            "time_ns": self.time_ns,
            "reason": self.reason,
            "mission_id": self.mission_id,
            "buoys_found": list(self.buoys_found),
        }


@dataclass(frozen=True, slots=True)
class IngestResult:
    """Everything :func:`mmframework.logs.reader.ingest_bag` extracted from a bag.

    Attributes:
        path: The path that was ingested, as given.
        format: ``ros1``, ``ros2-mcap`` or ``ros2-sqlite3``.
        events: Log events from ``/rosout`` and ``/rosout_agg``, in time order.
        results: Mission results from ``/mission_status``, in time order.
        memory_update: ``buoys_found`` (colours) and ``completed_missions``
            (tags whose status is SUCCESS), each in first-seen order.
        topics: Topic name to message type, for every topic in the bag.
        message_count: Number of messages read, all topics together.
        used_fallback_typestore: True when the embedded message definitions were
            unusable and a standard typestore decoded the messages.
        topic_counts: Messages read per topic.
        notes: Human-readable remarks about how the bag was read.
    """

    path: str
    format: BagFormat
    events: tuple[MissionEvent, ...] = ()
    results: tuple[MissionResult, ...] = ()
    memory_update: dict[str, object] = field(default_factory=dict)
    topics: dict[str, str] = field(default_factory=dict)
    message_count: int = 0
    used_fallback_typestore: bool = False
    topic_counts: dict[str, int] = field(default_factory=dict)
    notes: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, object]:
        """Return a JSON-serialisable dict (used by ``mmf ingest-bag --json``)."""
        return {
            "path": self.path,
            "format": self.format,
            "message_count": self.message_count,
            "used_fallback_typestore": self.used_fallback_typestore,
            "topics": dict(self.topics),
            "topic_counts": dict(self.topic_counts),
            "events": [event.to_dict() for event in self.events],
            "results": [result.to_dict() for result in self.results],
            "memory_update": dict(self.memory_update),
            "notes": list(self.notes),
        }
