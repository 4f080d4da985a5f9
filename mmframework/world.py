"""What the framework asks of a vehicle's world: the ``World`` protocol and its optional capabilities.

A world is what a vehicle plugin's ``make_world`` hook returns: the simulator or vehicle facade its
behaviours act on (they reach it as ``context.world`` and check its type themselves). Running a tree needs
nothing of it; the executor, the mission loop and the CLI use a few optional capabilities when a world has
them. Each capability is a small ``runtime_checkable`` Protocol, checked with ``isinstance`` where it is used,
and the functions below give the neutral behaviour of a world without it (tags never expand, nothing is a
stop message, no stop is pending, ...).

Protocols rather than a base class with neutral defaults, because the bundled worlds owe nothing to the
framework: RAMI's is a dataclass, Zeno's a simulator facade, a live vehicle's a view of its link. A base
class would make each of them inherit from the framework to be run, and a method whose name a plugin
misspelt would silently keep the base class's neutral default. With protocols a world implements only what
it has, mypy checks the methods it has against the protocol wherever it is passed as one, and each
capability is tested on its own.

Parameters are positional-only, so a world may name them as it likes (``adopt_memory(memory)`` or
``adopt_memory(values)``). A world served live over a link (``mmf vehicle --ros``) is a ``LiveWorld``
(``mmframework.link.live``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

if TYPE_CHECKING:
    from mmframework.logs.mission_events import BagFormat


@runtime_checkable
class World(Protocol):
    """Anything a vehicle's behaviours act on; the framework uses only the optional capabilities below."""


@runtime_checkable
class ExpandsAliases(Protocol):
    """A world whose tags may be aliases (Zeno's "make move A" is one move per buoy colour)."""

    def expand(self, tags: list[str], /) -> list[str]:
        """The tags with every alias replaced by the missions it stands for, in order."""
        ...


@runtime_checkable
class HasStopMessages(Protocol):
    """A world with stop messages: tags that run no tree but stop the guidance (thesis 6.2)."""

    def is_stop(self, tag: str, /) -> bool:
        """Whether ``tag`` is a stop message."""
        ...


@runtime_checkable
class Stoppable(Protocol):
    """A world that can stop its vehicle (a stop message, Ctrl-C, the operator's "stop")."""

    def stop(self, reason: str, /) -> bool | None:
        """Stop the guidance; True when a running mission was aborted (None: the world cannot tell)."""
        ...


@runtime_checkable
class RequestsStops(Protocol):
    """A world that can ask the running task to stop (its stop aborted the mission)."""

    def stop_requested(self) -> bool:
        """Whether the running task should stop at its next tick."""
        ...


@runtime_checkable
class NumbersQueues(Protocol):
    """A world that numbers the missions of a queue (Zeno's mission ids start from 1 per command)."""

    def new_queue(self) -> None:
        """A new command's queue starts."""
        ...


@runtime_checkable
class ReportsConfigProblem(Protocol):
    """A world configured from a file it re-reads, which may keep its last good version after a bad edit."""

    @property
    def config_problem(self) -> str | None:
        """The last invalid edit, ignored in favour of the last good configuration; None when all is fine."""
        ...


@runtime_checkable
class MissionClock(Protocol):
    """Anything that tells mission time in seconds (``bt.clock`` has the simulated and the wall clock)."""

    def now(self) -> float:
        """Seconds of mission time."""
        ...


@runtime_checkable
class HasClock(Protocol):
    """A world that keeps its own mission time (a simulator's clock); the executor then uses it."""

    @property
    def clock(self) -> MissionClock:
        """The mission clock."""
        ...


@runtime_checkable
class AdoptsMemory(Protocol):
    """A world that follows a memory changed outside the tasks (restored, or set by the operator)."""

    def adopt_memory(self, values: Mapping[str, Any], /) -> None:
        """Called by the executor with the memory before every task."""
        ...


@runtime_checkable
class Snapshots(Protocol):
    """A world that keeps knowledge outside the memory and can save it with a session (``mmf run --resume``)."""

    def snapshot(self) -> dict[str, Any]:
        """The world's state as JSON-able data."""
        ...

    def restore(self, state: Mapping[str, Any], /) -> None:
        """Take back a ``snapshot``; raises KeyError, TypeError or ValueError when it does not fit."""
        ...


@runtime_checkable
class PacedRealtime(Protocol):
    """A simulated world that paces itself to wall time (``mmf send --realtime``) instead of the executor."""

    @property
    def realtime(self) -> bool:
        """Whether the world runs at wall-clock pace."""
        ...

    @realtime.setter
    def realtime(self, value: bool) -> None: ...


@runtime_checkable
class RecordsBags(Protocol):
    """A world that records what its vehicle does to a ROS bag (``mmf send --bag``)."""

    def record(self, path: Path, format: BagFormat, /) -> None:
        """Start recording to a new bag at ``path``."""
        ...

    def close_recording(self) -> Path | None:
        """Finish the bag; its path, or None when nothing was recorded."""
        ...


@runtime_checkable
class Plottable(Protocol):
    """A world that draws its own map (``--plot``) when no plugin describes its scene."""

    def plot(self, path: Path, /) -> object:
        """Draw the map to a PNG at ``path``."""
        ...


# --------------------------------------------------------------------------- neutral behaviour


def expand(world: World | None, tags: Sequence[str]) -> list[str]:
    """The world's expansion of ``tags``; the tags as given for a world without aliases."""
    return list(world.expand(list(tags))) if isinstance(world, ExpandsAliases) else list(tags)


def is_stop(world: World | None, tag: str) -> bool:
    """Whether ``tag`` is one of the world's stop messages; never for a world without them."""
    return isinstance(world, HasStopMessages) and bool(world.is_stop(tag))


def stop(world: World | None, reason: str) -> bool:
    """Stop the world's vehicle; True when a running mission was aborted (never for a world that cannot stop)."""
    return isinstance(world, Stoppable) and bool(world.stop(reason))


def new_queue(world: World | None) -> None:
    """Tell the world a new queue starts; nothing for a world that does not number missions."""
    if isinstance(world, NumbersQueues):
        world.new_queue()


def config_problem(world: World | None) -> str | None:
    """The world's ignored configuration edit; None for a world without a configuration file."""
    return world.config_problem if isinstance(world, ReportsConfigProblem) else None


def adopt_memory(world: World | None, values: Mapping[str, Any]) -> None:
    """Let the world follow ``values``; nothing for a world that keeps no knowledge of its own."""
    if isinstance(world, AdoptsMemory):
        world.adopt_memory(values)


def snapshot(world: World | None) -> dict[str, Any] | None:
    """The world's saved state; None for a world that keeps nothing outside the memory."""
    return world.snapshot() if isinstance(world, Snapshots) else None


__all__ = [
    "AdoptsMemory",
    "ExpandsAliases",
    "HasClock",
    "HasStopMessages",
    "MissionClock",
    "NumbersQueues",
    "PacedRealtime",
    "Plottable",
    "RecordsBags",
    "ReportsConfigProblem",
    "RequestsStops",
    "Snapshots",
    "Stoppable",
    "World",
    "adopt_memory",
    "config_problem",
    "expand",
    "is_stop",
    "new_queue",
    "snapshot",
    "stop",
]
