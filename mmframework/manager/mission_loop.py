"""The one mission loop: how tasks run on a world, for the SLM manager and the rule-based `mmf send`.

Both managers (the SLM one of thesis figure 3 and the rule-based one of thesis 6.4) run their tasks through
a ``MissionRuntime``. It expands aliases, knows the world's stop messages, runs each task through a
``TaskRunner`` (the in-process executor, or a live vehicle over a link) while the world may ask it to stop,
and records completed tasks in the mission memory (``record_completed``: one rule for every manager).

``MissionRuntime.run_queue`` is the rule-based queue: tags in order, a stop message stops the guidance and
the queue goes on, a failure ends it unless ``keep_going``. The SLM manager keeps its own queue, which it
saves after every task, asks confirmations for and re-plans after a failure, and runs each task with
``MissionRuntime.run_task``. What ``run_queue`` does is told to a ``QueueObserver``; ``SendTranscript`` turns
it into the lines `mmf send` prints.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping, Sequence
from typing import TYPE_CHECKING, Any

from mmframework import world as worlds
from mmframework.errors import MmfError
from mmframework.world import PacedRealtime, RequestsStops

if TYPE_CHECKING:
    from mmframework.bt.executor import TaskResult
    from mmframework.catalogue import Vehicle
    from mmframework.logs.mission_events import MissionEvent
    from mmframework.memory import MissionMemory
    from mmframework.world import World

    from .runner import TaskRunner


def _never() -> bool:
    return False


def record_completed(memory: MissionMemory, field: str | None, tag: str) -> None:
    """Add ``tag`` to the memory's list of completed missions ``field`` (None: the spec keeps no such list).

    The rule, the same for every manager: the mission memory keeps the missions carried out since the
    session started, each once, in the order they first succeeded (the repeat check asks whether a
    mission "is among those already completed", thesis 6.5). A mission that succeeds again stays where it
    was; a failed or aborted one is not added.
    """
    if field is None:
        return
    done = list(memory[field])
    if tag not in done:
        memory.update({field: [*done, tag]}, source="manager")


class QueueObserver:
    """What ``MissionRuntime.run_queue`` tells, one method per moment; here each does nothing."""

    def config_problem(self, problem: str) -> None:
        """The world ignored an invalid configuration edit and runs on its last good configuration."""

    def task_start(self, tag: str) -> None:
        """The queue reached ``tag``."""

    def stopped(self, tag: str, aborted: bool) -> None:
        """``tag`` was a stop message; ``aborted``: it aborted a running mission."""

    def nothing_to_run(self, tag: str, description: str) -> None:
        """``tag`` is an operation without a subtree: it runs nothing."""

    def interrupted(self, tag: str) -> None:
        """The operator interrupted ``tag`` (Ctrl-C); the queue ends."""

    def task_result(self, result: TaskResult) -> None:
        """A task ended."""

    def dropped(self, rest: Sequence[str]) -> None:
        """A task did not succeed: the rest of the queue is not run."""


class MissionRuntime:
    """Runs tasks on a world through a ``TaskRunner``, with the world's optional capabilities.

    Args:
        runner: runs one task; its memory is the mission memory and its world the world.
        completed_field: memory field that lists completed missions (``manager.completed_field``).
        known: the tags a queue may hold besides stop messages; None accepts any tag.
        idle: tags that run no tree, with their description (operations without a subtree).
    """

    def __init__(
        self,
        runner: TaskRunner,
        *,
        completed_field: str | None,
        known: Collection[str] | None = None,
        idle: Mapping[str, str] | None = None,
    ) -> None:
        self.runner = runner
        self.completed_field = completed_field
        self.known = known
        self.idle = dict(idle or {})
        world = runner.world
        # Resolved once: it is asked before every tick.
        self._world_stop: Callable[[], bool] = world.stop_requested if isinstance(world, RequestsStops) else _never

    @property
    def world(self) -> World | None:
        """The world the tasks run on."""
        return self.runner.world

    @property
    def memory(self) -> MissionMemory:
        """The mission memory."""
        return self.runner.memory

    # ------------------------------------------------------------------ the world's optional parts

    def expand(self, tags: Sequence[str]) -> list[str]:
        """``tags`` with the world's aliases expanded."""
        return worlds.expand(self.world, tags)

    def is_stop(self, tag: str) -> bool:
        """Whether ``tag`` is one of the world's stop messages."""
        return worlds.is_stop(self.world, tag)

    def stop(self, reason: str) -> bool:
        """Stop the vehicle; True when a running mission was aborted."""
        return worlds.stop(self.world, reason)

    def new_queue(self) -> None:
        """A new queue starts (the world numbers its missions from 1 again)."""
        worlds.new_queue(self.world)

    def stop_requested(self) -> bool:
        """Whether the world asks the running task to stop."""
        return self._world_stop()

    # ------------------------------------------------------------------ running

    def run_task(
        self, tag: str, params: Mapping[str, Any] | None = None, *, should_stop: Callable[[], bool] = _never
    ) -> TaskResult:
        """Run ``tag`` until it ends; it stops when ``should_stop`` or the world asks. A success is recorded.

        A world's stop request left over from the task it aborted (Zeno clears it only when the next mission
        begins, at that task's first tick) does not count: only a request that appears while this task runs.
        """
        stale = self._world_stop()

        def stop_now() -> bool:
            nonlocal stale
            if should_stop():
                return True
            asked = self._world_stop()
            stale = stale and asked
            return asked and not stale

        result = self.runner.run_task(tag, params, should_stop=stop_now)
        if result.succeeded:
            record_completed(self.memory, self.completed_field, tag)
        return result

    def queue_for(self, tags: Sequence[str], observer: QueueObserver) -> list[str]:
        """The queue ``tags`` expand to, checked before anything runs.

        Raises:
            MmfError: a tag is neither known nor a stop message.
        """
        queue = self.expand(tags)
        if problem := worlds.config_problem(self.world):
            observer.config_problem(problem)
        if self.known is not None:
            for tag in queue:
                if tag not in self.known and not self.is_stop(tag):
                    raise MmfError(f"unknown mission {tag!r} (known: {', '.join(self.known)})")
        return queue

    def run_queue(self, queue: Sequence[str], observer: QueueObserver, *, keep_going: bool = False) -> list[TaskResult]:
        """Run ``queue`` in order (the rule-based manager); the results of the tasks that ran.

        A stop message stops the guidance and the queue goes on; a task that does not succeed ends the queue
        unless ``keep_going``; Ctrl-C stops the vehicle and ends it.
        """
        self.new_queue()
        results: list[TaskResult] = []
        for i, tag in enumerate(queue):
            observer.task_start(tag)
            if self.is_stop(tag):
                observer.stopped(tag, self.stop(f"'{tag}' received"))
                continue
            if tag in self.idle:
                observer.nothing_to_run(tag, self.idle[tag])
                continue
            try:
                result = self.run_task(tag)
            except KeyboardInterrupt:
                self.stop("interrupted by the operator")
                observer.interrupted(tag)
                break
            results.append(result)
            observer.task_result(result)
            if not result.succeeded and not keep_going:
                if rest := queue[i + 1 :]:
                    observer.dropped(rest)
                break
        return results


def rule_based_runtime(
    vehicle: Vehicle,
    world: World,
    *,
    memory: MissionMemory | None = None,
    realtime: bool = False,
) -> MissionRuntime:
    """The rule-based manager's runtime (`mmf send`): the in-process executor over ``world``.

    Args:
        vehicle: the vehicle (behaviours, its operations as they are now).
        world: the world ``make_world`` made.
        memory: the mission memory, carried across calls; a fresh one when None.
        realtime: run at wall-clock pace: a ``PacedRealtime`` world paces itself, otherwise the executor sleeps.
    """
    from dataclasses import replace

    from mmframework.bt.executor import Executor
    from mmframework.memory import MissionMemory

    spec = vehicle.spec
    operations = vehicle.operations()
    run_spec = spec.model_copy(update={"operations": operations})
    paced = isinstance(world, PacedRealtime)
    if realtime and isinstance(world, PacedRealtime):
        world.realtime = True
    memory = memory if memory is not None else MissionMemory(run_spec)
    executor = Executor(replace(vehicle, spec=run_spec), world=world, memory=memory, realtime=realtime and not paced)
    return MissionRuntime(
        executor,
        completed_field=spec.manager.completed_field,
        known=[op.tag for op in operations],
        idle={op.tag: op.description for op in operations if op.subtree is None},
    )


# --------------------------------------------------------------------------- what `mmf send` prints


def event_line(event: MissionEvent) -> str:
    """One mission event as `mmf send` and `mmf ingest-bag` print it."""
    return f"[{event.time_ns / 1e9:9.2f} s] {event.level:<5} {event.node}: {event.text}"


def memory_lines(memory: MissionMemory) -> list[str]:
    """The mission memory, one ``memory FIELD: VALUE`` line per field."""
    lines = []
    for name, value in memory.as_dict().items():
        shown = ", ".join(map(str, value)) if isinstance(value, list) else str(value)
        lines.append(f"memory {name}: {shown or 'none'}")
    return lines


class SendTranscript(QueueObserver):
    """Tells a queue the way `mmf send` prints it, one line at a time to ``say``.

    Args:
        say: takes one line (the CLI's ``echo``, or a transcript file's writer).
        verbose: also tell DEBUG lines and tree status changes.
    """

    def __init__(self, say: Callable[[str], None], *, verbose: bool = False) -> None:
        self.say = say
        self.verbose = verbose

    def config_problem(self, problem: str) -> None:
        self.say(f"warning: {problem} (the last good configuration is used)")

    def task_start(self, tag: str) -> None:
        self.say(f"== {tag}")

    def stopped(self, tag: str, aborted: bool) -> None:
        self.say("  guidance stopped" + (", running mission aborted" if aborted else ""))

    def nothing_to_run(self, tag: str, description: str) -> None:
        self.say(f"  nothing to run: {description}")

    def interrupted(self, tag: str) -> None:
        self.say("  interrupted: mission aborted")

    def task_result(self, result: TaskResult) -> None:
        for event in result.events:
            if self.verbose or (event.topic == "/rosout" and event.level != "DEBUG"):
                self.say(f"  {event_line(event)}")
        reason = f" ({result.reason})" if result.reason else ""
        self.say(f"  -> {result.status} after {result.finished - result.started:.1f} s of mission time{reason}")

    def dropped(self, rest: Sequence[str]) -> None:
        self.say(f"Remaining missions were: {', '.join(rest)}.")


__all__ = [
    "MissionRuntime",
    "QueueObserver",
    "SendTranscript",
    "event_line",
    "memory_lines",
    "record_completed",
    "rule_based_runtime",
]
