"""What a behavior-tree leaf gets from the executor: the world, the running operation and an event sink."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from mmframework.world import World

MEMORY_NAMESPACE = "/memory"
"""Blackboard namespace of the mission memory: field ``yellow_buoys`` is key ``/memory/yellow_buoys``."""


@dataclass
class LeafContext:
    """Shared by every leaf of one executor.

    Attributes:
        world: the vehicle's world or simulator, made by the ``make_world`` hook (None when there is none).
        emit: ``emit(level, text)`` records a mission event (level DEBUG/INFO/WARN/ERROR), timestamped by
            the executor, in the running task's event list.
        params: parameters of the operation being run (spec defaults merged with the plan's).
        clock: mission time in seconds (simulated time when the world has a clock).
        memory_defaults: every memory field's value at mission start, for leaves that reset the memory.
        task: tag of the operation being run (None outside a task, e.g. while ``mmf tree`` builds).
    """

    world: World | None = None
    emit: Callable[[str, str], None] = field(default=lambda level, text: None)
    params: dict[str, Any] = field(default_factory=dict)
    clock: Callable[[], float] = field(default=lambda: 0.0)
    memory_defaults: dict[str, Any] = field(default_factory=dict)
    task: str | None = None
