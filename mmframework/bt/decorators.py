"""Decorators py_trees lacks: a timeout on mission time instead of wall time."""

from __future__ import annotations

from collections.abc import Callable

import py_trees
from py_trees.common import Status


class MissionTimeout(py_trees.decorators.Decorator):
    """Fail when the child is still RUNNING after ``duration`` seconds of mission time.

    py_trees' ``Timeout`` reads ``time.monotonic()``; a simulator that runs faster than real time needs the
    mission clock, so this reads ``clock`` instead.

    Args:
        name: node name.
        child: the decorated node.
        duration: mission seconds the child may run.
        clock: mission time in seconds (``LeafContext.clock``).
        emit: optional ``emit(level, text)`` to say that the time ran out.
    """

    def __init__(
        self,
        name: str,
        child: py_trees.behaviour.Behaviour,
        duration: float,
        clock: Callable[[], float],
        emit: Callable[[str, str], None] | None = None,
    ) -> None:
        super().__init__(name=name, child=child)
        self.duration = duration
        self.clock = clock
        self.emit = emit
        self.finish_time = 0.0

    def initialise(self) -> None:
        """Start the countdown when the decorator is entered."""
        self.finish_time = self.clock() + self.duration
        self.feedback_message = ""

    def update(self) -> Status:
        """The child's status, or FAILURE once the mission time is up while it still runs."""
        if self.decorated.status == Status.RUNNING and self.clock() >= self.finish_time:
            self.feedback_message = "timed out"
            # Cancel the child ourselves: the decorator's stop() only stops a RUNNING child, which is fine,
            # but doing it here keeps the order of events (child INVALID before the decorator's FAILURE).
            self.decorated.stop(Status.INVALID)
            if self.emit is not None:
                self.emit("WARN", f"'{self.decorated.name}' timed out after {self.duration:g} s of mission time")
            return Status.FAILURE
        if self.decorated.status == Status.RUNNING:
            self.feedback_message = f"{self.finish_time - self.clock():g} s left"
        else:
            self.feedback_message = ""
        return self.decorated.status
