"""What the manager needs from a link to a live vehicle, whatever carries it (ROS 1 today, ROS 2 later)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol

from mmframework.logs.mission_events import MissionEvent

FinalState = Literal["SUCCESS", "FAILURE", "ABORTED", "UNKNOWN"]
"""UNKNOWN: the link gave up on the mission and the vehicle did not confirm it dropped it, so it may still run."""


@dataclass(frozen=True)
class MissionStart:
    """A mission the link sent.

    Attributes:
        mission_id: the id the link wrote into the start message; the vehicle's statuses carry it back.
        tag: the tag it was started for.
        sent: the link's monotonic clock when the message left, s.
    """

    mission_id: int
    tag: str
    sent: float


@dataclass(frozen=True)
class MissionOutcome:
    """How a mission ended, as the vehicle reported it (or as the link concluded when the vehicle went silent).

    Attributes:
        state: SUCCESS, FAILURE or ABORTED as the vehicle reported it; FAILURE also for a start the link gave up
            on and the vehicle confirmed it dropped; UNKNOWN when it may still run (never FAILURE then).
        reason: the vehicle's reason (or the link's, e.g. the link was lost); empty on SUCCESS.
        events: the vehicle's log lines of this mission, in order.
        objects: the memory fields the vehicle's mission objects fill (e.g. ``buoys_found``), last report.
        start_latency: seconds from sending the start message to the vehicle's RUNNING status; None if none came.
        link_lost: the link concluded the vehicle is gone (no heartbeat within the declared timeout).
    """

    state: FinalState
    reason: str = ""
    events: tuple[MissionEvent, ...] = ()
    objects: Mapping[str, Any] = field(default_factory=dict)
    start_latency: float | None = None
    link_lost: bool = False


class MissionLink(Protocol):
    """A connection to one live vehicle's mission interface."""

    def open(self) -> None:
        """Connect (e.g. to the ROS master); raises ``LinkError`` with one readable line when it cannot."""

    def start(self, tag: str, fields: Mapping[str, Any]) -> MissionStart:
        """Send the start message of ``tag`` filled with ``fields`` (the link adds the mission id)."""

    def wait(self, start: MissionStart, should_stop: Callable[[], bool]) -> MissionOutcome:
        """Block until the mission's outcome; ``should_stop()`` True sends the stop message first.

        A start that does not begin in time, or a lost link, makes the link tell the vehicle to drop the
        mission; the outcome is FAILURE only when the vehicle confirms it, else UNKNOWN.
        """

    def stop(self, reason: str) -> None:
        """Send the stop message (it aborts whatever mission runs)."""

    def notes(self) -> list[str]:
        """Things the link ignored and wants the operator to know (e.g. a status for an unknown mission id)."""

    def close(self) -> None:
        """Disconnect."""
