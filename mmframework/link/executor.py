"""Runs the manager's tasks on a live vehicle through a ``MissionLink``: the executor's contract, no tree here.

The vehicle runs the behavior tree; this side sends the start message, waits for the final status and turns
the vehicle's log lines and mission objects into the ``TaskResult`` and the memory the manager already uses,
so planning, failure contexts and re-plans work as with the in-process executor.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

from mmframework.bt.task_events import LOG_TOPIC
from mmframework.bt.task_result import TaskResult
from mmframework.logs.levels import Level
from mmframework.logs.mission_events import MissionEvent
from mmframework.memory import MissionMemory

if TYPE_CHECKING:
    from mmframework.spec.models import VehicleSpec

    from .protocol import MissionLink
    from .spec import LinkSpec

LINK_TOPIC = "/link"
"""Topic of the events the link itself adds (start latency, link lost): they are not the vehicle's lines."""


class LinkWorld:
    """The manager's view of a live vehicle: aliases and stop messages (``mmframework.world`` protocols)."""

    def __init__(self, link_spec: LinkSpec, link: MissionLink) -> None:
        """Read tags from ``link_spec``; stop through ``link``."""
        self.link_spec = link_spec
        self.link = link

    def expand(self, tags: list[str]) -> list[str]:
        """Aliases from the link's table expanded."""
        return self.link_spec.expand(tags)

    def is_stop(self, tag: str) -> bool:
        """Whether ``tag`` is the stop message."""
        return self.link_spec.is_stop(tag)

    def stop(self, reason: str) -> None:
        """Send the stop message."""
        self.link.stop(reason)

    def stop_requested(self) -> bool:
        """The vehicle handles stops itself; nothing is pending here."""
        return False

    def new_queue(self) -> None:
        """Nothing to reset: the vehicle numbers its own missions."""


class LinkExecutor:
    """The executor contract (``run_task``, ``memory``, ``world``) over a link to a live vehicle.

    Args:
        spec: the vehicle spec (its memory fields).
        link_spec: the link file and its table.
        link: an opened link.
        memory: the mission memory; a fresh default one when None.
    """

    def __init__(
        self, spec: VehicleSpec, link_spec: LinkSpec, link: MissionLink, memory: MissionMemory | None = None
    ) -> None:
        self.spec = spec
        self.link_spec = link_spec
        self.link = link
        self.memory = memory if memory is not None else MissionMemory(spec)
        self.world = LinkWorld(link_spec, link)
        self.latencies: list[float] = []
        self._last_events: tuple[MissionEvent, ...] = ()

    @property
    def running_events(self) -> tuple[MissionEvent, ...]:
        """The events of the last finished task: over the link they arrive with the mission's final status."""
        return self._last_events

    def run_task(
        self,
        tag: str,
        params: Mapping[str, Any] | None = None,
        *,
        should_stop: Callable[[], bool] = lambda: False,
        max_ticks: int | None = None,
    ) -> TaskResult:
        """Start ``tag`` on the vehicle and wait for its final status.

        Raises:
            LinkSpecError: the link's table has no such tag.
        """
        del max_ticks  # the vehicle bounds its own trees; the link bounds silence (timeouts.link_lost_s)
        fields = self.link_spec.fields_of(tag)
        before = self.memory.as_dict()
        start = self.link.start(tag, fields)
        try:
            outcome = self.link.wait(start, should_stop)
        except KeyboardInterrupt:
            # Ctrl-C is the operator's abort: the vehicle must stop too, and its ABORTED status ends the task.
            self.link.stop("interrupted by the operator")
            outcome = self.link.wait(start, lambda: False)
        events = list(outcome.events)
        # The link's own lines are stamped beside the vehicle's: the start before its first, the rest after its last.
        first_ns = events[0].time_ns if events else time.time_ns()
        last_ns = events[-1].time_ns if events else first_ns
        if outcome.start_latency is not None:
            self.latencies.append(outcome.start_latency)
            text = f"Mission started {outcome.start_latency * 1000:.1f} ms after it was sent."
            events.insert(0, _link_event(first_ns, "DEBUG", text))
        # Ignored statuses and the like go to the session log with the task, off the failure context's topic.
        events += [_link_event(last_ns, "WARN", note) for note in self.link.notes()]
        if outcome.link_lost or outcome.state == "UNKNOWN":
            # On the log topic, so the failure context (or the operator's question) says what happened.
            events.append(_link_event(last_ns, "ERROR", outcome.reason, LOG_TOPIC))
        if outcome.objects:
            self.memory.update(dict(outcome.objects), source=f"mission objects of {tag!r}")
        after = self.memory.as_dict()
        self._last_events = tuple(events)
        started = events[0].time_ns / 1e9 if events else 0.0
        finished = events[-1].time_ns / 1e9 if events else started
        return TaskResult(
            tag=tag,
            status=outcome.state,
            events=tuple(events),
            ticks=0,
            started=started,
            finished=finished,
            memory_changes={k: (before[k], after[k]) for k in after if before.get(k) != after[k]},
            params=dict(params or {}),
            reason=outcome.reason,
        )


def _link_event(stamp_ns: int, level: Level, text: str, topic: str = LINK_TOPIC) -> MissionEvent:
    return MissionEvent(stamp_ns, level, "/mmf_link", text, topic)
