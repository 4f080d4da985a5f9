"""What the manager runs its tasks on: the in-process ``Executor``, or a ``LinkExecutor`` over a live vehicle."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any, Protocol

if TYPE_CHECKING:
    from mmframework.bt.executor import TaskResult
    from mmframework.logs.mission_events import MissionEvent
    from mmframework.memory import MissionMemory
    from mmframework.world import World


class TaskRunner(Protocol):
    """Runs one task to its end and keeps the mission memory; ``world`` is what it runs on (``mmframework.world``)."""

    memory: MissionMemory

    @property
    def world(self) -> World | None:
        """The world the tasks run on."""

    @property
    def running_events(self) -> tuple[MissionEvent, ...]:
        """The events of the task running now (or the last one) so far: the console's live view."""

    def run_task(
        self, tag: str, params: Mapping[str, Any] | None = None, *, should_stop: Callable[[], bool] = ...
    ) -> TaskResult:
        """Run ``tag`` until it succeeds, fails or is stopped."""
