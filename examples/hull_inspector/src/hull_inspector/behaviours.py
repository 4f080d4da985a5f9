"""Behavior-tree leaves of hull_inspector (``hull_inspector.*``): each acts on the HullWorld, says what it
did in natural language and writes the memory fields it changes. Conditions answer in one tick."""

from __future__ import annotations

from typing import Any, ClassVar

from py_trees.common import Status

from mmframework.bt.context import LeafContext
from mmframework.bt.leaves import Step
from mmframework.errors import MmfError
from mmframework.hookspecs import RegisterBehaviour

from .world import HullWorld


class HullStep(Step):
    """A step on the HullWorld; every step may drain the battery, so every step writes ``battery``."""

    writes: ClassVar[tuple[str, ...]] = ("battery",)

    def setup(self, **kwargs: Any) -> None:
        """Fail at set-up, naming the leaf, when the executor's world is not a HullWorld."""
        if not isinstance(self.context.world, HullWorld):
            got = type(self.context.world).__name__
            raise MmfError(f"behaviour {self.name!r} needs a HullWorld as context.world, got {got}")

    @property
    def world(self) -> HullWorld:
        world = self.context.world
        assert isinstance(world, HullWorld)  # checked in setup()
        return world

    def finish(self) -> Status:
        status = self.act()
        self.memory.battery = self.world.battery_level
        return status

    def act(self) -> Status:
        """The step's outcome once its ticks are over."""
        return Status.SUCCESS


class CheckSubmerged(HullStep):
    """``hull_inspector.check_submerged``: the vehicle has left the dock."""

    def __init__(self, name: str, context: LeafContext) -> None:
        super().__init__(name, context, ticks=1)

    def act(self) -> Status:
        return self.fail("Task FAILED - vehicle is docked, dive first") if self.world.docked else Status.SUCCESS


class CheckBattery(HullStep):
    """``hull_inspector.check_battery``: the battery is not low."""

    def __init__(self, name: str, context: LeafContext) -> None:
        super().__init__(name, context, ticks=1)

    def act(self) -> Status:
        return self.fail("Task FAILED - battery low") if self.world.battery_level == "low" else Status.SUCCESS


class Dive(HullStep):
    """``hull_inspector.dive``: leave the dock and dive to ``depth`` metres beside the hull."""

    writes = ("battery", "docked")

    def __init__(self, name: str, context: LeafContext, *, depth: float = 5.0, ticks: int = 2) -> None:
        super().__init__(name, context, ticks=ticks)
        self.depth = depth

    def act(self) -> Status:
        self.world.dive(self.depth)
        self.memory.docked = False
        self.log(f"At {self.depth:.0f} m depth beside the hull.")
        return Status.SUCCESS


class Transect(HullStep):
    """``hull_inspector.transect``: sweep the hull bow to stern, counting the anomalies seen."""

    writes = ("battery", "anomalies_found")

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 4) -> None:
        super().__init__(name, context, ticks=ticks)

    def act(self) -> Status:
        new = self.world.transect()
        self.memory.anomalies_found = min(3, len(self.world.found))
        seen = ", ".join(f"{a.kind} at {a.at:.0f} m" for a in new) or "no new anomaly"
        self.log(f"Hull transect done: {seen}.")
        return Status.SUCCESS


class CheckAnomalyPending(HullStep):
    """``hull_inspector.check_anomaly_pending``: a found anomaly is still to be inspected."""

    def __init__(self, name: str, context: LeafContext) -> None:
        super().__init__(name, context, ticks=1)

    def act(self) -> Status:
        if self.world.next_anomaly() is None:
            return self.fail("Task FAILED - no anomaly left to inspect")
        return Status.SUCCESS


class Inspect(HullStep):
    """``hull_inspector.inspect``: close in on the next anomaly and measure it."""

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 2) -> None:
        super().__init__(name, context, ticks=ticks)

    def act(self) -> Status:
        anomaly = self.world.inspect()
        self.log(
            f"Anomaly {self.world.inspected} inspected: {anomaly.kind}, {anomaly.size_cm:g} cm, {anomaly.at:.0f} m."
        )
        return Status.SUCCESS


class Photograph(HullStep):
    """``hull_inspector.photograph``: photograph what the camera faces (the last anomaly inspected)."""

    def __init__(self, name: str, context: LeafContext) -> None:
        super().__init__(name, context, ticks=1)

    def act(self) -> Status:
        self.log(f"Saved {self.world.photograph()}.")
        return Status.SUCCESS


class ReturnToDock(HullStep):
    """``hull_inspector.return_to_dock``: surface at the dock and charge."""

    writes = ("battery", "docked")

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 3) -> None:
        super().__init__(name, context, ticks=ticks)

    def act(self) -> Status:
        self.world.return_to_dock()
        self.memory.docked = True
        self.log("Docked; battery charging.")
        return Status.SUCCESS


class Abort(HullStep):
    """``hull_inspector.abort``: stop the work and surface where the vehicle is."""

    def __init__(self, name: str, context: LeafContext) -> None:
        super().__init__(name, context, ticks=1)

    def act(self) -> Status:
        self.world.abort()
        self.log("Mission aborted: surfacing now.", "WARN")
        return Status.SUCCESS


LEAVES: dict[str, type[HullStep]] = {
    "check_submerged": CheckSubmerged,
    "check_battery": CheckBattery,
    "dive": Dive,
    "transect": Transect,
    "check_anomaly_pending": CheckAnomalyPending,
    "inspect": Inspect,
    "photograph": Photograph,
    "return_to_dock": ReturnToDock,
    "abort": Abort,
}


def register(callback: RegisterBehaviour) -> None:
    """Register every leaf as ``hull_inspector.<name>``."""
    for name, leaf in LEAVES.items():
        callback(f"hull_inspector.{name}", leaf)
