"""The zeno.* behavior-tree leaves: each drives the simulator some steps per tick, RUNNING until done.

Every mission tree starts with ``zeno.start_mission`` (which resolves the dispatched tag in the missions
file) and ends with ``zeno.mission_succeeded``; a selector falls back to ``zeno.report_failure`` (wrapped in
``success_is_failure``, so the step that really failed stays the task's ``failed_step``). Lines follow the
thesis's mission logs ("Survey operations are underway.", "Mission FAILED - target buoy NOT found").
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import py_trees
from py_trees.common import Status

from mmframework.bt.blackboard import memory_client
from mmframework.bt.context import LeafContext
from mmframework.errors import MmfError
from mmframework.hookspecs import RegisterBehaviour

from .journal import ActiveMission, Mark
from .objects import FoundBuoy
from .sim.geodesy import NE
from .sim.perception import Buoy
from .world import BT_NODE, GUIDANCE_NODE, PERCEPTION_NODE, ZenoWorld

BUOYS_FIELD = "buoys_found"
"""Memory field (list of colours) mirrored from the mission objects when the spec declares it."""

TARGET = "target"
"""``find: target`` means the colour in the mission's SIMM message."""


class ZenoLeaf(py_trees.behaviour.Behaviour):
    """Base of the zeno leaves: world access, logging to the executor and the bag, failure bookkeeping.

    Subclasses implement ``begin`` (first tick: set the guidance up, or return a final status) and
    ``step`` (later ticks).
    """

    def __init__(self, name: str, context: LeafContext) -> None:
        """Create the leaf; ``context.world`` is checked when it runs, so trees also build for display."""
        super().__init__(name=name)
        self.context = context
        mirrored = BUOYS_FIELD in context.memory_defaults
        self._memory = memory_client(self, write=(BUOYS_FIELD,)) if mirrored else None
        self._first = True

    @property
    def world(self) -> ZenoWorld:
        """The zeno world the leaf acts on."""
        world = self.context.world
        if not isinstance(world, ZenoWorld):
            msg = f"{self.name}: zeno.* behaviours need the zeno_ros world, got {type(world).__name__}"
            raise MmfError(msg)
        return world

    def initialise(self) -> None:
        """Start a fresh run of the leaf."""
        self._first = True

    def update(self) -> Status:
        """``begin`` on the first tick, then ``step``; a stop or a configuration error ends the leaf."""
        try:
            world = self.world
            if world.stop_requested() and not isinstance(self, StartMission):
                return Status.FAILURE  # aborted: the executor's should_stop ends the tree at the next tick
            if self._first:
                self._first = False
                early = self.begin()
                if early is not None:
                    return early
            return self.step()
        except MmfError as exc:
            return self.fail(str(exc), "ERROR")

    def begin(self) -> Status | None:
        """First-tick work; a status ends the leaf at once, None carries on with ``step``."""
        return None

    def step(self) -> Status:
        """Work of the following ticks."""
        return Status.SUCCESS

    # ------------------------------------------------------------------ helpers

    @property
    def mission(self) -> ActiveMission:
        """The running mission."""
        return self.world.require_mission()

    def say(self, text: str, level: str = "INFO", node: str = BT_NODE) -> None:
        """A mission event: to the executor's event list and to ``/rosout``."""
        self.context.emit(level, text)
        if isinstance(self.context.world, ZenoWorld):
            self.context.world.log(level, text, node)

    def fail(self, text: str, level: str = "WARN") -> Status:
        """Report why the leaf failed and return FAILURE."""
        self.say(text, level)
        if isinstance(self.context.world, ZenoWorld):
            self.world.note_problem(text)
        return Status.FAILURE

    def cancel(self, what: str, point: NE) -> Status:
        """Cancel the mission because ``what`` leaves the safe area at ``point``."""
        geo = self.world.to_geo(point)
        return self.fail(
            f"{what} is outside the safe area ({geo.latitude:.8f}, {geo.longitude:.8f}) - mission cancelled",
            "ERROR",
        )

    def advance(self) -> bool:
        """Run the simulator one tick; log recognised buoys. Returns whether the guidance plan is done."""
        report, found = self.world.advance()
        for buoy in found:
            geo = self.world.to_geo(buoy.position)
            self.say(f"Buoy detected: {buoy.color} at ({geo.latitude:.8f}, {geo.longitude:.8f}).", node=PERCEPTION_NODE)
        if found and self._memory is not None:
            setattr(self._memory, BUOYS_FIELD, self.world.objects.colors())
        return report.done

    def color(self, find: str) -> str:
        """The colour ``find`` stands for (``target``: the SIMM's)."""
        return self.mission.simm.color if find == TARGET else find

    def terminate(self, new_status: Status) -> None:
        """Stop the guidance when a parent interrupts the leaf while it drives the vehicle (an abort).

        ``self.status`` is still the old one here; a leaf that had already finished is reset to INVALID by
        its parent too, and must not stop the plan a later leaf is following.
        """
        if new_status == Status.INVALID and self.status == Status.RUNNING and isinstance(self.context.world, ZenoWorld):
            self.world.sim.stop()


def _check_find(find: str) -> str:
    if find != TARGET and (not find.isalpha() or not find.islower()) and find != "":
        msg = f"find must be 'target', a lowercase colour or empty, got {find!r}"
        raise ValueError(msg)
    return find


def _check_count(count: int) -> int:
    if isinstance(count, bool) or not isinstance(count, int) or count < 1:
        msg = f"count must be a positive integer, got {count!r}"
        raise ValueError(msg)
    return count


class StartMission(ZenoLeaf):
    """``zeno.start_mission``: resolve the dispatched tag (missions file re-read) and reset the mission.

    Args:
        announce: the line that names the mission kind, e.g. "Move mission started.".
        tag: the mission tag; default the executor's current task.
    """

    def __init__(self, name: str, context: LeafContext, *, announce: str = "", tag: str | None = None) -> None:
        """Create the leaf."""
        super().__init__(name, context)
        self.announce = announce
        self.tag = tag

    def begin(self) -> Status | None:
        """Begin the mission in the world."""
        tag = self.tag or self.context.task
        if not tag:
            return self.fail("No mission tag to start (not run by the executor).", "ERROR")
        world = self.world
        mission = world.begin_mission(tag)
        if world.missions.last_error is not None:
            self.say(
                f"Invalid missions file edit ignored, last good configuration kept: {world.missions.last_error}", "WARN"
            )
        self.say(f"Mission {mission.number} started.")
        self.say("Mission reset initiated.")
        if self.announce:
            self.say(self.announce)
        return Status.SUCCESS


class GoTo(ZenoLeaf):
    """``zeno.goto``: reach the SIMM's coordinates in a straight line, then its yaw if ``use_yaw``."""

    def begin(self) -> Status | None:
        """Send the goal to the guidance."""
        simm = self.mission.simm
        target = self.world.to_local(simm)
        self.say("Goal operations are underway.", node=GUIDANCE_NODE)
        self.say("System is configuring parameters.", node=GUIDANCE_NODE)
        plan = self.world.sim.guidance.goal(target, self.world.final_yaw(simm))
        outside = self.world.execute(plan, Mark("goal", self.mission.tag, plan.waypoints))
        if outside is not None:
            return self.cancel("Goal", outside)
        self.say("Guidance is ready.", node=GUIDANCE_NODE)
        return None

    def step(self) -> Status:
        """Drive towards the goal."""
        if not self.advance():
            return Status.RUNNING
        self.say("Goal was reached successfully.", node=GUIDANCE_NODE)
        return Status.SUCCESS


class Survey(ZenoLeaf):
    """``zeno.survey``: cover a disc with a lawnmower (entered from outside) or a spiral from the centre.

    Args:
        find: stop early once ``count`` buoys of this colour are known ("target": the SIMM's colour;
            empty: survey the whole path).
        count: how many buoys of that colour end the survey.
        center: "mission" (the SIMM's coordinates) or "found" (the first buoy found of colour ``find``).
        radius: survey radius, m; default the SIMM's.
        spiral: spiral pattern; default the SIMM's ``use_spiral``.
    """

    def __init__(
        self,
        name: str,
        context: LeafContext,
        *,
        find: str = "",
        count: int = 1,
        center: str = "mission",
        radius: float | None = None,
        spiral: bool | None = None,
    ) -> None:
        """Create the leaf, checking its parameters."""
        super().__init__(name, context)
        self.find = _check_find(find)
        self.count = _check_count(count)
        if center not in ("mission", "found"):
            msg = f"center must be 'mission' or 'found', got {center!r}"
            raise ValueError(msg)
        if center == "found" and not find:
            msg = "center 'found' needs find"
            raise ValueError(msg)
        if radius is not None and (isinstance(radius, bool) or not isinstance(radius, int | float) or radius <= 0):
            msg = f"radius must be a positive number, got {radius!r}"
            raise ValueError(msg)
        self.center = center
        self.radius = radius
        self.spiral = spiral
        self._wanted = ""

    def _satisfied(self) -> bool:
        return bool(self._wanted) and len(self.world.objects.of_color(self._wanted)) >= self.count

    def begin(self) -> Status | None:
        """Plan the survey and hand it to the guidance."""
        simm = self.mission.simm
        world = self.world
        self._wanted = self.color(self.find) if self.find else ""
        if self._satisfied():
            self.say(f"The {self._wanted} buoy is already in mission memory - survey not needed.")
            return Status.SUCCESS
        found = self.center == "found"
        center = world.objects.of_color(self._wanted)[0].position if found else world.to_local(simm)
        radius = self.radius if self.radius is not None else simm.radius
        spiral = self.spiral if self.spiral is not None else simm.use_spiral
        self.say("Survey operations are underway.")
        self.say("System is configuring parameters.", node=GUIDANCE_NODE)
        plan = world.sim.guidance.survey(center, radius, spiral_pattern=spiral, start=world.sim.state.position)
        self.say("Initiating survey operations.", node=GUIDANCE_NODE)
        outside = world.execute(plan, Mark("survey", self.mission.tag, plan.waypoints, center, radius))
        if outside is not None:
            return self.cancel("Survey path", outside)
        self.say("Guidance is ready.", node=GUIDANCE_NODE)
        self.say("System and guidance are ready.")
        self.say("Survey operations are underway.")
        return None

    def step(self) -> Status:
        """Follow the survey path; stop when the wanted buoys are known."""
        done = self.advance()
        if self._satisfied():
            self.world.sim.stop()
            self.say(f"The {self._wanted} buoy was found - survey stopped.")
            return Status.SUCCESS
        if not done:
            return Status.RUNNING
        self.say("Survey was completed successfully.")
        return Status.SUCCESS


class CheckBuoyMemory(ZenoLeaf):
    """``zeno.check_buoy_memory``: SUCCESS when a buoy of colour ``find`` is in the mission objects."""

    def __init__(self, name: str, context: LeafContext, *, find: str = TARGET) -> None:
        """Create the leaf."""
        super().__init__(name, context)
        self.find = _check_find(find) or TARGET

    def begin(self) -> Status | None:
        """Look the buoy up."""
        objects = self.world.objects
        self.say("Checking mission memory for buoy information.")
        self.say(f"Loaded {len(objects)} buoys from mission memory.")
        if objects.of_color(self.color(self.find)):
            self.say("Buoy position loaded from memory.")
            return Status.SUCCESS
        # A branch, not a complaint: INFO keeps it out of the task's failure reason.
        self.say("Buoy not in memory - executing FindBuoy mission...")
        return Status.FAILURE


class BuoyFound(ZenoLeaf):
    """``zeno.buoy_found``: SUCCESS when ``count`` buoys of colour ``find`` are known, else the mission fails.

    Args:
        find: the colour ("target": the SIMM's).
        count: how many are needed.
        missing: the line logged when they are not.
    """

    def __init__(
        self,
        name: str,
        context: LeafContext,
        *,
        find: str = TARGET,
        count: int = 1,
        missing: str = "Mission FAILED - target buoy NOT found",
    ) -> None:
        """Create the leaf."""
        super().__init__(name, context)
        self.find = _check_find(find) or TARGET
        self.count = _check_count(count)
        self.missing = missing

    def begin(self) -> Status | None:
        """Check the mission objects."""
        color = self.color(self.find)
        if len(self.world.objects.of_color(color)) >= self.count:
            self.say(f"Target buoy found: {color}." if self.count == 1 else f"{self.count} {color} buoys found.")
            return Status.SUCCESS
        return self.fail(self.missing, "ERROR")


def gate_crossing(first: NE, second: NE, vehicle: NE, clearance: float) -> tuple[NE, NE]:
    """Two points ``clearance`` m either side of the gate's midpoint, the one on the vehicle's side first."""
    mid = NE((first.north + second.north) / 2.0, (first.east + second.east) / 2.0)
    along = first.bearing_to(second)
    side_a = mid.offset(clearance, along + math.pi / 2.0)
    side_b = mid.offset(clearance, along - math.pi / 2.0)
    if vehicle.distance_to(side_b) < vehicle.distance_to(side_a):
        side_a, side_b = side_b, side_a
    return side_a, side_b


class PassGate(ZenoLeaf):
    """``zeno.pass_gate``: through the two yellow buoys, from 1 m in front of their line to 1 m behind it."""

    def __init__(self, name: str, context: LeafContext, *, clearance: float = 1.0) -> None:
        """Create the leaf."""
        super().__init__(name, context)
        if isinstance(clearance, bool) or not isinstance(clearance, int | float) or clearance <= 0:
            msg = f"clearance must be a positive number, got {clearance!r}"
            raise ValueError(msg)
        self.clearance = float(clearance)

    def begin(self) -> Status | None:
        """Compute the crossing points and follow them."""
        world = self.world
        gate = world.objects.of_color("yellow")
        if len(gate) < 2:
            return self.fail("Mission FAILED - gate buoys NOT found", "ERROR")
        points = gate_crossing(gate[0].position, gate[1].position, world.sim.state.position, self.clearance)
        self.say("Gate buoys located - computing the crossing waypoints.")
        plan = world.sim.guidance.path(points, "gate crossing")
        outside = world.execute(plan, Mark("gate", self.mission.tag, plan.waypoints))
        if outside is not None:
            return self.cancel("Gate crossing waypoint", outside)
        self.say("Crossing the gate.")
        return None

    def step(self) -> Status:
        """Follow the crossing points."""
        if not self.advance():
            return Status.RUNNING
        self.say("Gate crossed successfully.")
        return Status.SUCCESS


def diamond(center: NE, distance: float, vehicle: NE) -> tuple[NE, ...]:
    """Four points ``distance`` m north, east, south and west of ``center``, clockwise from the nearest."""
    points = [center.offset(distance, k * math.pi / 2.0) for k in range(4)]
    nearest = min(range(4), key=lambda k: vehicle.distance_to(points[k]))
    return tuple(points[nearest:] + points[:nearest])


class MoveAroundBuoy(ZenoLeaf):
    """``zeno.move_around_buoy``: reach four points around the buoy of colour ``find``, in sequence."""

    def __init__(self, name: str, context: LeafContext, *, find: str = TARGET, distance: float = 1.5) -> None:
        """Create the leaf."""
        super().__init__(name, context)
        self.find = _check_find(find) or TARGET
        if isinstance(distance, bool) or not isinstance(distance, int | float) or distance <= 0:
            msg = f"distance must be a positive number, got {distance!r}"
            raise ValueError(msg)
        self.distance = float(distance)
        self._reported = 0

    def begin(self) -> Status | None:
        """Compute the four points and follow them."""
        world = self.world
        color = self.color(self.find)
        known: tuple[FoundBuoy, ...] = world.objects.of_color(color)
        if not known:
            return self.fail("Mission FAILED - target buoy NOT found", "ERROR")
        points = diamond(known[0].position, self.distance, world.sim.state.position)
        self.say(f"Computing the move points around the {color} buoy.")
        plan = world.sim.guidance.path(points, "move around buoy")
        outside = world.execute(plan, Mark("move", self.mission.tag, plan.waypoints))
        if outside is not None:
            return self.cancel("Move point", outside)
        self._reported = 0
        return None

    def step(self) -> Status:
        """Follow the points, reporting each one reached."""
        done = self.advance()
        reached = len(self.world.sim.follower.waypoints) if done else self.world.sim.follower.reached
        for k in range(self._reported, reached):
            self.say(f"Move point {k + 1} of 4 reached.", node=GUIDANCE_NODE)
        self._reported = reached
        if not done:
            return Status.RUNNING
        self.say("Move completed successfully.")
        return Status.SUCCESS


class AreaMapped(ZenoLeaf):
    """``zeno.area_mapped``: SUCCESS only when every buoy of the buoy field has been found."""

    def begin(self) -> Status | None:
        """Compare the mission objects with the buoy field."""
        field: tuple[Buoy, ...] = self.world.scenario.buoys
        found = sum(1 for b in field if self.world.objects.has(b.id))
        if found == len(field):
            self.say(f"All {len(field)} buoys of the area were found.")
            return Status.SUCCESS
        return self.fail(f"Mission FAILED - {found} of {len(field)} buoys found", "ERROR")


class MissionSucceeded(ZenoLeaf):
    """``zeno.mission_succeeded``: log the success and record the SUCCESS status."""

    def begin(self) -> Status | None:
        """Close the mission."""
        self.mission  # noqa: B018 - raises when no mission runs
        self.say("Mission completed successfully.")
        self.world.end_mission("SUCCESS")
        return Status.SUCCESS


class ReportFailure(ZenoLeaf):
    """``zeno.report_failure``: log "The mission failed." and record FAILURE; returns SUCCESS.

    It succeeds at reporting: wrap it in ``success_is_failure`` so the tree fails while the leaf that
    really failed stays the task's ``failed_step``.
    """

    def update(self) -> Status:
        """Report once; an aborted mission keeps its ABORTED status."""
        world = self.context.world
        if isinstance(world, ZenoWorld) and world.mission is not None and world.mission.status == "RUNNING":
            # INFO: the line that says why is the ERROR just before; it stays the task's failure reason.
            self.say("The mission failed.")
            world.end_mission("FAILURE")
        return Status.SUCCESS


BEHAVIOURS: dict[str, Callable[..., Any]] = {
    "zeno.start_mission": StartMission,
    "zeno.goto": GoTo,
    "zeno.survey": Survey,
    "zeno.check_buoy_memory": CheckBuoyMemory,
    "zeno.buoy_found": BuoyFound,
    "zeno.pass_gate": PassGate,
    "zeno.move_around_buoy": MoveAroundBuoy,
    "zeno.area_mapped": AreaMapped,
    "zeno.mission_succeeded": MissionSucceeded,
    "zeno.report_failure": ReportFailure,
}
"""Behaviour name to leaf class; each is called ``factory(name=..., context=..., **params)``."""


def register_zeno_behaviours(register: RegisterBehaviour) -> None:
    """Register every zeno.* leaf."""
    for name, factory in BEHAVIOURS.items():
        register(name, factory)
