"""The executor: runs one operation's subtree to SUCCESS, FAILURE or ABORTED and records what happened.

A tick loop over a ``py_trees.trees.BehaviourTree``. Before every tick it asks ``should_stop()``, so a
``stop``/``abort`` from the manager lands at the next tick. During the tick a visitor records every node's
status change and attributes the lines behaviours emit to the node that emitted them; after the tick the
memory is collected from the blackboard (validated by ``MissionMemory.update``) and the mission clock moves
on by one tick period.
"""

from __future__ import annotations

import contextlib
import time
import uuid
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

import py_trees
from py_trees.common import Status

from mmframework.catalogue import as_vehicle
from mmframework.errors import MmfError
from mmframework.memory import MissionMemory
from mmframework.world import HasClock, MissionClock, adopt_memory

from .blackboard import MemoryBlackboard
from .builder import behaviour_registry, build_tree
from .clock import SimulatedClock, WallClock
from .context import LeafContext
from .errors import TaskError
from .task_events import LOG_TOPIC, log_event, memory_event, status_event
from .task_result import TaskResult, TaskStatus

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.logs.mission_events import MissionEvent
    from mmframework.spec.models import Operation, VehicleSpec
    from mmframework.world import World

DEFAULT_MAX_TICKS = 10_000
"""Ticks after which a task that still runs is failed (a tree that never finishes is a bug)."""

_PARAM_TYPES: dict[str, tuple[type, ...]] = {"str": (str,), "int": (int,), "float": (int, float), "bool": (bool,)}


class _TickVisitor(py_trees.visitors.VisitorBase):
    """Hands every node to the executor right after it ticked (its new status is set)."""

    def __init__(self, on_ticked: Callable[[py_trees.behaviour.Behaviour], None]) -> None:
        super().__init__(full=False)
        self.on_ticked = on_ticked

    def run(self, behaviour: py_trees.behaviour.Behaviour) -> None:
        self.on_ticked(behaviour)


class Executor:
    """Runs operations of one vehicle on one world, one task at a time.

    Trees are built on first use of a subtree and kept, so ``one_shot`` decorators hold for the executor's
    life (one mission); every run starts from a tree reset to INVALID. Leaves read the task's tag and
    parameters from ``context.task`` and ``context.params`` when they initialise.

    Args:
        vehicle: the vehicle (``PluginHost.vehicle``): its spec's ``behavior_trees``, its behaviours and its
            operations, asked of its plugin at every lookup (a missions file that is reloaded); a bare spec
            with ``behaviours`` for tests and tools that run trees without plugins.
        world: what the leaves act on (``vehicle.make_world(...)``); a ``HasClock`` world's clock, when it is a
            ``MissionClock``, is the mission clock, and an ``AdoptsMemory`` world is given the memory before
            every task, so it can follow a memory that changed outside the tasks (restored from a saved
            session, set by the operator). See ``mmframework.world``.
        memory: the mission memory; leaves see it on the blackboard under ``/memory``. A fresh default
            memory when None.
        clock: mission clock; default the world's clock, else a ``SimulatedClock`` (or a ``WallClock``
            when ``realtime``).
        tick_period: mission seconds between ticks; a ``SimulatedClock`` is advanced by it after each tick.
        realtime: sleep ``tick_period`` wall seconds between ticks (real vehicles); off for simulation.
        behaviours: overrides the vehicle's behaviours: a behaviour ``Registry`` or a mapping of name to
            leaf factory.
    """

    def __init__(
        self,
        vehicle: Vehicle | VehicleSpec,
        world: World | None = None,
        memory: MissionMemory | None = None,
        *,
        clock: MissionClock | None = None,
        tick_period: float = 1.0,
        realtime: bool = False,
        behaviours: Any = None,
    ) -> None:
        if tick_period <= 0:
            msg = f"tick_period must be positive, got {tick_period}"
            raise ValueError(msg)
        self.vehicle = as_vehicle(vehicle)
        spec = self.spec = self.vehicle.spec
        self.registry = behaviour_registry(self.vehicle.behaviours if behaviours is None else behaviours)
        self.world = world
        self.memory = memory if memory is not None else MissionMemory(spec)
        if clock is None and isinstance(world, HasClock) and isinstance(world.clock, MissionClock):
            clock = world.clock
        self.clock: MissionClock = clock or (WallClock() if realtime else SimulatedClock())
        self.tick_period = tick_period
        self.realtime = realtime
        self.context = LeafContext(
            world=world,
            emit=self._emit,
            clock=self.clock.now,
            memory_defaults={f.name: f.default for f in spec.memory},
        )
        self._trees: dict[str, py_trees.trees.BehaviourTree] = {}
        self._pending: list[tuple[float, str, str]] = []
        self._events: list[MissionEvent] = []
        self._statuses: dict[uuid.UUID, Status] = {}
        self._root_id: uuid.UUID | None = None
        self._failed_leaf: str | None = None
        self._failed_node: str | None = None

    # ------------------------------------------------------------------ operations

    def operation(self, tag: str) -> Operation:
        """The spec operation of ``tag``.

        Raises:
            TaskError: no operation has this tag.
        """
        try:
            return self.spec.operation(tag)
        except KeyError:
            pass
        extra = self.vehicle.extra_operations()
        for op in extra:
            if op.tag == tag:
                return op
        known = ", ".join([*self.spec.tags, *(op.tag for op in extra)])
        msg = f"unknown operation tag {tag!r} (known: {known})"
        raise TaskError(msg)

    def subtree_of(self, tag: str) -> str:
        """The subtree run for ``tag``.

        Raises:
            TaskError: an unknown tag, or an operation with ``subtree: null`` (the manager handles those).
        """
        op = self.operation(tag)
        if op.subtree is None:
            msg = (
                f"operation {tag!r} has no subtree (subtree: null) and cannot be executed; "
                "the manager handles it itself"
            )
            raise TaskError(msg)
        return op.subtree

    def resolve_params(self, tag: str, params: Mapping[str, Any] | None = None) -> dict[str, Any]:
        """The operation's parameter defaults overridden by ``params``, type-checked.

        Raises:
            TaskError: a parameter the operation does not declare, or a value of the wrong type.
        """
        op = self.operation(tag)
        declared = {p.name: p for p in op.parameters}
        values = {p.name: p.default for p in op.parameters}
        for name, value in (params or {}).items():
            if name not in declared:
                known = ", ".join(declared) or "none"
                msg = f"operation {tag!r} has no parameter {name!r} (known: {known})"
                raise TaskError(msg)
            kind = declared[name].type
            wrong_bool = isinstance(value, bool) and kind in {"int", "float"}
            if value is not None and (wrong_bool or not isinstance(value, _PARAM_TYPES[kind])):
                msg = f"operation {tag!r}: parameter {name!r} must be {kind}, got {type(value).__name__} {value!r}"
                raise TaskError(msg)
            values[name] = value
        return values

    def tree(self, tag: str) -> py_trees.trees.BehaviourTree:
        """The set-up behaviour tree of ``tag``'s subtree; built on first use and kept per subtree.

        Raises:
            TaskError: see ``subtree_of``.
            TreeBuildError: the subtree does not build (unknown behaviour, bad params).
        """
        subtree = self.subtree_of(tag)
        if subtree not in self._trees:
            root = build_tree(self.spec, subtree, self.registry, self.context)
            tree = py_trees.trees.BehaviourTree(root)
            # Infinite timeout: py_trees' timed setup uses signals, which fail outside the main thread.
            tree.setup(timeout=py_trees.common.Duration.INFINITE)
            tree.add_visitor(_TickVisitor(self._ticked))
            self._trees[subtree] = tree
        return self._trees[subtree]

    # ------------------------------------------------------------------ running

    @property
    def running_events(self) -> tuple[MissionEvent, ...]:
        """The events of the task running now (or the last one), so far: a live view for consoles."""
        return tuple(self._events)

    def run_task(
        self,
        tag: str,
        params: Mapping[str, Any] | None = None,
        *,
        should_stop: Callable[[], bool] = lambda: False,
        max_ticks: int = DEFAULT_MAX_TICKS,
    ) -> TaskResult:
        """Tick the subtree of ``tag`` until it succeeds, fails, is stopped or runs out of ticks.

        Args:
            tag: the operation tag.
            params: operation parameters (merged over the spec defaults), seen by leaves as
                ``context.params``.
            should_stop: asked before every tick; True stops the tree (``stop(INVALID)``) and the task ends
                ABORTED.
            max_ticks: a task still running after this many ticks is stopped and ends in FAILURE.

        Returns:
            The task result with its events; the memory holds what the leaves wrote.

        Raises:
            TaskError: an unknown tag, an operation without subtree, bad parameters, or a behaviour that
                wrote a value that does not fit its memory field (the tree is stopped first).
            TreeBuildError: the subtree does not build.
        """
        resolved = self.resolve_params(tag, params)
        tree = self.tree(tag)
        root = tree.root
        self.context.params = resolved
        self.context.task = tag
        # Start from INVALID so the events of this run do not compare against the last run's statuses.
        root.stop(Status.INVALID)
        self._statuses = {node.id: node.status for node in root.iterate()}
        self._pending.clear()
        self._events = []
        self._root_id, self._failed_leaf, self._failed_node = root.id, None, None
        bridge = MemoryBlackboard(self.memory)
        before = self.memory.as_dict()
        adopt_memory(self.world, before)
        started = self.clock.now()
        ticks = 0
        status: TaskStatus | None = None
        reason = ""
        try:
            bridge.publish()
            while status is None:
                if should_stop():
                    root.stop(Status.INVALID)
                    self._sweep(root)
                    status, reason = "ABORTED", "stopped before the next tick"
                    break
                if ticks >= max_ticks:
                    root.stop(Status.INVALID)
                    self._sweep(root)
                    reason = f"still running after {max_ticks} ticks"
                    self._events.append(log_event(self.clock.now(), "ERROR", root.name, f"Task {reason}."))
                    status = "FAILURE"
                    break
                # Only failures of the final tick explain the task's failure (a retried leaf does not).
                self._failed_leaf = self._failed_node = None
                tree.tick()
                ticks += 1
                self._sweep(root)
                self._collect_memory(bridge, tag)
                finished = root.status in (Status.SUCCESS, Status.FAILURE)
                # Every tick lasts one period, the last one too, so consecutive tasks never share a stamp.
                self._wait(sleep=not finished)
                if finished:
                    status = "SUCCESS" if root.status == Status.SUCCESS else "FAILURE"
        except MmfError as exc:
            _stop_quietly(root)
            msg = f"task {tag!r}: {exc}"
            raise TaskError(msg) from None
        except BaseException:
            _stop_quietly(root)
            raise
        finally:
            bridge.close()
            self.context.task = None
        after = self.memory.as_dict()
        changes = {k: (before[k], after[k]) for k in after if before.get(k) != after[k]}
        if status == "FAILURE" and not reason:
            reason = _last_complaint(self._events)
        failed_step = (self._failed_leaf or self._failed_node) if status == "FAILURE" else None
        return TaskResult(
            tag=tag,
            status=status,
            events=tuple(self._events),
            ticks=ticks,
            started=started,
            finished=self.clock.now(),
            memory_changes=changes,
            params=resolved,
            reason=reason,
            failed_step=failed_step,
        )

    def _wait(self, *, sleep: bool) -> None:
        if isinstance(self.clock, SimulatedClock):
            self.clock.advance(self.tick_period)
        if self.realtime and sleep:
            time.sleep(self.tick_period)

    # ------------------------------------------------------------------ recording

    def _emit(self, level: str, text: str) -> None:
        # Held until the emitting node finishes its tick, so the line is attributed to it.
        self._pending.append((self.clock.now(), level, text))

    def _flush(self, node: str) -> None:
        for when, level, text in self._pending:
            self._events.append(log_event(when, level, node, text))
        self._pending.clear()

    def _ticked(self, node: py_trees.behaviour.Behaviour) -> None:
        self._flush(node.name)
        self._record(node)

    def _record(self, node: py_trees.behaviour.Behaviour) -> None:
        old = self._statuses.get(node.id, Status.INVALID)
        if node.status != old:
            self._events.append(status_event(self.clock.now(), node.name, old.value, node.status.value))
            self._statuses[node.id] = node.status
            if node.status == Status.FAILURE and node.id != self._root_id:
                self._failed_node = node.name
                if not node.children:
                    self._failed_leaf = node.name

    def _sweep(self, root: py_trees.behaviour.Behaviour) -> None:
        """Record changes made outside a node's own tick (children stopped by a parent, an abort)."""
        self._flush(root.name)
        for node in root.iterate():
            self._record(node)

    def _collect_memory(self, bridge: MemoryBlackboard, tag: str) -> None:
        for name, (old, new) in bridge.collect(source=f"behaviour in task {tag!r}").items():
            self._events.append(memory_event(self.clock.now(), name, old, new))


def _stop_quietly(root: py_trees.behaviour.Behaviour) -> None:
    """Stop a tree after an error without hiding the error behind a second one from a leaf."""
    # The original error is the one worth reporting.
    with contextlib.suppress(Exception):
        root.stop(Status.INVALID)


def _last_complaint(events: list[MissionEvent]) -> str:
    """The last WARN-or-worse line a behaviour emitted: usually why the task failed."""
    for event in reversed(events):
        if event.topic == LOG_TOPIC and event.level in {"WARN", "ERROR", "FATAL"}:
            return event.to_sentence()
    return ""


__all__ = ["DEFAULT_MAX_TICKS", "Executor", "TaskResult", "TaskStatus"]
