"""Leaves every vehicle can use (``core.*``) and ``Step``, the base class of multi-tick action leaves.

Leaves follow py_trees' lifecycle: ``__init__`` takes configuration (checked at once, so a bad spec fails
when the tree is built), ``initialise()`` does the just-in-time checks of each run, ``update()`` the work.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, ClassVar

import py_trees
from py_trees.common import Status

from mmframework.hookspecs import RegisterBehaviour

from .blackboard import memory_client
from .context import LeafContext


class Step(py_trees.behaviour.Behaviour):
    """An action that takes a few ticks: RUNNING until done, then SUCCESS or FAILURE.

    Subclasses override ``start`` (checks on the first tick; return a status to end at once), ``done``
    (extra completion condition, e.g. mission time for a move) and ``finish`` (the outcome). Memory fields
    named in ``reads``/``writes`` are available as attributes of ``self.memory``.

    Args:
        name: node name.
        context: the executor's leaf context.
        ticks: ticks the step takes at least, the first included (>= 1).
    """

    reads: ClassVar[tuple[str, ...]] = ()
    writes: ClassVar[tuple[str, ...]] = ()

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 3) -> None:
        super().__init__(name=name)
        if isinstance(ticks, bool) or not isinstance(ticks, int) or ticks < 1:
            msg = f"ticks must be a positive integer, got {ticks!r}"
            raise ValueError(msg)
        self.context = context
        self.ticks = ticks
        self.memory = memory_client(self, read=self.reads, write=self.writes)
        self.elapsed = 0
        self.started_at = 0.0

    def initialise(self) -> None:
        """Restart the tick count and note when the step began."""
        self.elapsed = 0
        self.started_at = self.context.clock()

    def update(self) -> Status:
        """``start`` on the first tick, RUNNING while not done, then ``finish``."""
        if self.elapsed == 0:
            early = self.start()
            if early is not None:
                return early
        self.elapsed += 1
        if self.elapsed < self.ticks or not self.done():
            return Status.RUNNING
        return self.finish()

    def start(self) -> Status | None:
        """First-tick checks; a status ends the step at once, None carries on."""
        return None

    def done(self) -> bool:
        """Whether the work is complete once the minimum ticks have passed."""
        return True

    def finish(self) -> Status:
        """The outcome once done."""
        return Status.SUCCESS

    def mission_time(self) -> float:
        """Mission seconds since this run of the step began."""
        return self.context.clock() - self.started_at

    def log(self, text: str, level: str = "INFO") -> None:
        """Emit a mission event in natural language."""
        self.context.emit(level, text)

    def fail(self, text: str) -> Status:
        """Say why the step failed (WARN) and return FAILURE."""
        self.log(text, "WARN")
        return Status.FAILURE


def _check_field(context: LeafContext, field: str) -> None:
    # Without defaults (a tree built for display only) nothing can be checked here.
    if context.memory_defaults and field not in context.memory_defaults:
        msg = f"unknown memory field {field!r} (known: {', '.join(context.memory_defaults)})"
        raise ValueError(msg)


class Succeed(Step):
    """``core.succeed``: SUCCESS after ``ticks`` ticks."""


class Fail(Step):
    """``core.fail``: FAILURE after ``ticks`` ticks, saying ``message`` when given."""

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 1, message: str | None = None) -> None:
        super().__init__(name, context, ticks=ticks)
        self.message = message

    def finish(self) -> Status:
        if self.message:
            return self.fail(self.message)
        return Status.FAILURE


class Log(Step):
    """``core.log``: emit ``message`` at ``level`` and succeed."""

    def __init__(self, name: str, context: LeafContext, *, message: str, level: str = "INFO", ticks: int = 1) -> None:
        super().__init__(name, context, ticks=ticks)
        from mmframework.logs.levels import normalize_level

        self.message = message
        self.level = normalize_level(level)

    def start(self) -> Status | None:
        self.log(self.message, self.level)
        return None


class Wait(Step):
    """``core.wait``: RUNNING for ``ticks`` ticks and, when given, ``seconds`` of mission time."""

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 3, seconds: float | None = None) -> None:
        super().__init__(name, context, ticks=ticks)
        if seconds is not None and seconds < 0:
            msg = f"seconds must not be negative, got {seconds}"
            raise ValueError(msg)
        self.seconds = seconds

    def done(self) -> bool:
        return self.seconds is None or self.mission_time() >= self.seconds


_COMPARISONS: dict[str, Callable[[Any, Any], bool]] = {
    "equals": lambda value, ref: bool(value == ref),
    "not_equals": lambda value, ref: bool(value != ref),
    "at_least": lambda value, ref: bool(value >= ref),
    "at_most": lambda value, ref: bool(value <= ref),
    "contains": lambda value, ref: ref in value,
}


class CheckMemory(py_trees.behaviour.Behaviour):
    """``core.check_memory``: a condition on one memory field, SUCCESS when it holds, else FAILURE.

    Args:
        name: node name.
        context: the executor's leaf context.
        field: the memory field.
        equals, not_equals, at_least, at_most, contains: at most one comparison; with none the field's
            truth value is tested.
        message: said (WARN) when the condition does not hold.
    """

    def __init__(
        self, name: str, context: LeafContext, *, field: str, message: str | None = None, **comparison: Any
    ) -> None:
        super().__init__(name=name)
        _check_field(context, field)
        unknown = set(comparison) - set(_COMPARISONS)
        if unknown or len(comparison) > 1:
            msg = f"expected at most one of {', '.join(_COMPARISONS)}, got {', '.join(sorted(comparison))}"
            raise ValueError(msg)
        self.context = context
        self.field = field
        self.message = message
        self.comparison = next(iter(comparison.items()), None)
        self.memory = memory_client(self, read=[field])

    def update(self) -> Status:
        value = self.memory.get(self.field)
        if self.comparison is None:
            holds = bool(value)
        else:
            op, ref = self.comparison
            holds = _COMPARISONS[op](value, ref)
        if holds:
            return Status.SUCCESS
        if self.message:
            self.context.emit("WARN", self.message)
        return Status.FAILURE


class SetMemory(py_trees.behaviour.Behaviour):
    """``core.set_memory``: write ``value`` into memory ``field`` and succeed."""

    def __init__(self, name: str, context: LeafContext, *, field: str, value: Any) -> None:
        super().__init__(name=name)
        _check_field(context, field)
        self.field = field
        self.value = value
        self.memory = memory_client(self, write=[field])

    def update(self) -> Status:
        self.memory.set(self.field, self.value, overwrite=True)
        return Status.SUCCESS


class ResetMemory(py_trees.behaviour.Behaviour):
    """``core.reset_memory``: every memory field back to its mission-start value."""

    def __init__(self, name: str, context: LeafContext) -> None:
        super().__init__(name=name)
        self.context = context
        self.memory = memory_client(self, write=list(context.memory_defaults))

    def update(self) -> Status:
        for field, value in self.context.memory_defaults.items():
            self.memory.set(field, value if not isinstance(value, list) else list(value), overwrite=True)
        self.context.emit("INFO", "Mission memory cleared.")
        return Status.SUCCESS


CORE_BEHAVIOURS: dict[str, Callable[..., py_trees.behaviour.Behaviour]] = {
    "core.succeed": Succeed,
    "core.fail": Fail,
    "core.log": Log,
    "core.wait": Wait,
    "core.check_memory": CheckMemory,
    "core.set_memory": SetMemory,
    "core.reset_memory": ResetMemory,
}
"""The built-in generic leaves, registered by ``mmframework.builtins``."""


def register_core_behaviours(register: RegisterBehaviour) -> None:
    """Register every ``core.*`` leaf through a ``register_behaviours`` callback."""
    for name, factory in CORE_BEHAVIOURS.items():
        register(name, factory)


__all__ = [
    "CORE_BEHAVIOURS",
    "CheckMemory",
    "Fail",
    "Log",
    "ResetMemory",
    "SetMemory",
    "Step",
    "Succeed",
    "Wait",
    "register_core_behaviours",
]
