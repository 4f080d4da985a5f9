"""The PoC's behavior-tree leaves (``rami.*``): each acts on the World, reports in natural language and
writes the mission memory fields it affects, through its blackboard client, exactly as the fields mean.

Actions take a few ticks (RUNNING first), so a stop lands between their first tick and their outcome;
conditions (``check_*``) answer in one tick. Failures say why, in the thesis's words
("Task FAILED - gate position unknown").
"""

from __future__ import annotations

from typing import Any, ClassVar

import py_trees
from py_trees.common import Status

from mmframework.bt.context import LeafContext
from mmframework.bt.leaves import Step
from mmframework.errors import MmfError
from mmframework.hookspecs import RegisterBehaviour

from .world import Buoy, Pipe, World, describe, path_length

MEMORY_FIELDS = (
    "target_acquired",
    "yellow_buoys",
    "potential_buoys",
    "pipeline_found",
    "damaged_pipe_found",
    "valve_closed",
    "ring",
    "main_pipe_found",
    "main_pipe_markers_found",
)
"""The rami_poc memory fields the leaves write."""


class RamiStep(Step):
    """A step on the rami_poc World (``context.world``), checked when the tree is set up."""

    def setup(self, **kwargs: Any) -> None:
        """Check that the executor gave the leaves a rami_poc World."""
        if not isinstance(self.context.world, World):
            got = type(self.context.world).__name__
            msg = f"behaviour {self.name!r} needs the rami_poc World as context.world, got {got}"
            raise MmfError(msg)

    @property
    def world(self) -> World:
        """The World the step acts on."""
        world = self.context.world
        assert isinstance(world, World)  # checked in setup()
        return world


class RamiCondition(RamiStep):
    """A one-tick check that says why when it fails."""

    message: ClassVar[str] = "Task FAILED"

    def __init__(self, name: str, context: LeafContext, *, complain: bool = True) -> None:
        super().__init__(name, context, ticks=1)
        self.complain = complain

    def holds(self) -> bool:
        """Whether the condition is true."""
        raise NotImplementedError

    def finish(self) -> Status:
        if self.holds():
            return Status.SUCCESS
        return self.fail(self.message) if self.complain else Status.FAILURE


# --------------------------------------------------------------------------- TBM-1: waypoint


class AcquireTarget(RamiStep):
    """``rami.acquire_target``: activate the receiver and take the waypoint the UAV sends."""

    writes = ("target_acquired",)

    def start(self) -> Status | None:
        self.log("Receiver activated, waiting for the waypoint.")
        return None

    def finish(self) -> Status:
        waypoint = self.world.receive_waypoint()
        if waypoint is None:
            return self.fail("Task FAILED - no waypoint received")
        self.memory.target_acquired = True
        self.log(f"Target acquired: waypoint at {describe(waypoint)}.")
        return Status.SUCCESS


class ComputePathToWaypoint(RamiStep):
    """``rami.compute_path_to_waypoint``: plan the path to the received waypoint."""

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 1) -> None:
        super().__init__(name, context, ticks=ticks)

    def finish(self) -> Status:
        start = self.world.position
        path = self.world.plan_path_to_waypoint()
        if path is None:
            return self.fail("Task FAILED - no waypoint to reach")
        self.log(f"Path to the waypoint computed ({path_length(start, path):.1f} m).")
        return Status.SUCCESS


class FollowPath(RamiStep):
    """``rami.follow_path``: follow the planned path at cruise speed; ``report`` is said on arrival."""

    def __init__(
        self, name: str, context: LeafContext, *, report: str = "Destination reached.", ticks: int = 2
    ) -> None:
        super().__init__(name, context, ticks=ticks)
        self.report = report
        self.duration = 0.0

    def start(self) -> Status | None:
        if not self.world.path:
            return self.fail("Task FAILED - no path to follow")
        self.duration = self.world.travel_time(self.world.path)
        self.log(f"Following the path ({self.duration:.0f} s).")
        return None

    def done(self) -> bool:
        return self.mission_time() >= self.duration

    def finish(self) -> Status:
        position = self.world.follow_path()
        self.log(f"{self.report} Vehicle at {describe(position)}.")
        return Status.SUCCESS

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID and self.elapsed > 0 and self.world.path:
            self.log("Path following interrupted.", "WARN")


# --------------------------------------------------------------------------- TBM-1: gate


class CheckGateKnown(RamiCondition):
    """``rami.check_gate_known``: both yellow buoys, hence the gate position, are known."""

    message = "Task FAILED - gate position unknown"

    def holds(self) -> bool:
        return self.world.gate is not None


class CheckGateIncomplete(RamiCondition):
    """``rami.check_gate_incomplete``: a yellow buoy of the gate is still to be found."""

    message = "Task FAILED - both yellow buoys are already known"

    def holds(self) -> bool:
        return self.world.yellow_buoys < 2


class SearchYellowBuoy(RamiStep):
    """``rami.search_yellow_buoy``: one survey sweep for a yellow buoy (it can miss in poor visibility)."""

    writes = ("yellow_buoys",)

    def start(self) -> Status | None:
        self.log("Survey for a yellow buoy is underway.")
        return None

    def finish(self) -> Status:
        buoy = self.world.search_yellow_buoy()
        if buoy is None:
            return self.fail("No yellow buoy detected")
        self.memory.yellow_buoys = self.world.yellow_buoys
        self.log(f"Yellow buoy found at {describe(buoy.position)}.")
        return Status.SUCCESS


class ReportGate(RamiStep):
    """``rami.report_gate``: say how much of the gate is known."""

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 1) -> None:
        super().__init__(name, context, ticks=ticks)

    def finish(self) -> Status:
        if self.world.gate is not None:
            self.log(f"Gate found: both yellow buoys known, centre at {describe(self.world.gate.centre)}.")
        else:
            self.log(f"Gate partial: {self.world.yellow_buoys} of 2 yellow buoys known.")
        return Status.SUCCESS


class ComputeCrossingPath(RamiStep):
    """``rami.compute_crossing_path``: approach, centre and exit points across the gate."""

    def __init__(self, name: str, context: LeafContext, *, margin: float = 3.0, ticks: int = 1) -> None:
        super().__init__(name, context, ticks=ticks)
        if margin <= 0:
            msg = f"margin must be positive, got {margin}"
            raise ValueError(msg)
        self.margin = margin

    def finish(self) -> Status:
        path = self.world.plan_crossing_path(self.margin)
        if path is None:
            return self.fail("Task FAILED - gate position unknown")
        self.log(f"Crossing path computed through the gate centre at {describe(path[1])}.")
        return Status.SUCCESS


# --------------------------------------------------------------------------- TBM-1: buoy area

# How the vehicle reacts to each buoy colour (the rule book asks for a colour-specific move).
COLOUR_MOVES = {
    "red": "turning around it clockwise",
    "green": "turning around it counterclockwise",
    "blue": "passing over it",
    "yellow": "passing it on the left",
}


class Survey(RamiStep):
    """``rami.survey``: a sonar survey of the buoy area that marks interesting points as potential buoys."""

    writes = ("potential_buoys",)

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 4) -> None:
        super().__init__(name, context, ticks=ticks)

    def start(self) -> Status | None:
        self.log("Survey operations are underway.")
        return None

    def finish(self) -> Status:
        points = self.world.survey_area()
        self.memory.potential_buoys = bool(points)
        if points:
            self.log(f"Survey completed: {len(points)} potential buoys detected in the buoy area.")
        else:
            self.log("Survey completed: no potential buoys in the buoy area.")
        return Status.SUCCESS


class CheckPotentialBuoys(RamiCondition):
    """``rami.check_potential_buoys``: the survey left interesting points to verify."""

    message = "Task FAILED - no potential buoys to map"

    def holds(self) -> bool:
        return bool(self.world.interesting_points)


class MapArea(RamiStep):
    """``rami.map_area``: visit each potential buoy, verify it with the camera, react to its colour.

    Takes ``ticks_per_point`` ticks per interesting point; the map is the World's list of buoys.
    """

    writes = ("potential_buoys",)

    def __init__(self, name: str, context: LeafContext, *, ticks_per_point: int = 2) -> None:
        super().__init__(name, context, ticks=1)
        if ticks_per_point < 1:
            msg = f"ticks_per_point must be positive, got {ticks_per_point}"
            raise ValueError(msg)
        self.ticks_per_point = ticks_per_point
        self.queue: list[tuple[float, float, float]] = []
        self.mapped: list[Buoy] = []

    def initialise(self) -> None:
        super().initialise()
        self.queue = list(self.world.interesting_points)
        self.mapped = []

    def start(self) -> Status | None:
        if not self.queue:
            return self.fail("Task FAILED - no potential buoys to map")
        self.log(f"Mapping the buoy area: {len(self.queue)} potential buoys to verify.")
        return None

    def done(self) -> bool:
        # One interesting point every ticks_per_point ticks.
        if self.queue and self.elapsed % self.ticks_per_point == 0:
            point = self.queue.pop(0)
            buoy = self.world.verify_point(point)
            if buoy is None:
                self.log(f"The contact at {describe(point)} is not a buoy.")
            else:
                self.mapped.append(buoy)
                move = COLOUR_MOVES.get(buoy.colour, "taking a picture of it")
                self.log(f"{buoy.colour.capitalize()} buoy verified at {describe(point)}, {move}.")
        return not self.queue

    def finish(self) -> Status:
        self.world.finish_mapping()
        self.memory.potential_buoys = False
        if self.mapped:
            colours = ", ".join(b.colour for b in self.mapped)
            self.log(f"Buoy area mapped: {len(self.mapped)} buoys ({colours}).")
        else:
            self.log("Buoy area mapped: none of the potential buoys is a buoy.")
        return Status.SUCCESS


# --------------------------------------------------------------------------- TBM-2: pipeline structure


class FindGivenPipeline(RamiStep):
    """``rami.find_given_pipeline``: survey for the structure whose console shows the given ID.

    The ID is the operation's ``pipeline_id`` parameter, else this node's ``pipeline_id``, else the
    scenario's given pipeline.
    """

    writes = ("pipeline_found",)

    def __init__(self, name: str, context: LeafContext, *, pipeline_id: int | None = None, ticks: int = 4) -> None:
        super().__init__(name, context, ticks=ticks)
        self.default_id = pipeline_id
        self.wanted: int | None = None

    def initialise(self) -> None:
        super().initialise()
        given = self.context.params.get("pipeline_id")
        self.wanted = given if given is not None else self.default_id
        if self.wanted is None:
            self.wanted = self.world.given_pipeline_id()

    def start(self) -> Status | None:
        if self.wanted is None:
            return self.fail("Task FAILED - no pipeline ID given")
        self.log(f"Survey for pipeline ID {self.wanted} is underway.")
        return None

    def finish(self) -> Status:
        found = self.world.search_pipelines()
        for pipeline in found:
            if pipeline.console_marker != self.wanted:
                self.log(f"Pipeline ID {pipeline.console_marker} found, not the requested one.")
        match = next((p for p in found if p.console_marker == self.wanted), None)
        if match is None:
            if not found:
                return self.fail("Task FAILED - no pipeline structure found")
            return self.fail(f"Task FAILED - pipeline ID {self.wanted} not found")
        self.world.select_pipeline(match)
        self.memory.pipeline_found = True
        self.log(f"Pipeline ID {self.wanted} found.")
        return Status.SUCCESS


class CheckPipelineKnown(RamiCondition):
    """``rami.check_pipeline_known``: the given pipeline structure was found."""

    message = "Task FAILED - pipeline structure unknown"

    def holds(self) -> bool:
        return self.world.target_pipeline is not None


class InspectPipes(RamiStep):
    """``rami.inspect_pipes``: check both yellow pipes for the red damage marker, ``ticks_per_pipe`` each."""

    writes = ("damaged_pipe_found",)

    def __init__(self, name: str, context: LeafContext, *, ticks_per_pipe: int = 2) -> None:
        super().__init__(name, context, ticks=1)
        if ticks_per_pipe < 1:
            msg = f"ticks_per_pipe must be positive, got {ticks_per_pipe}"
            raise ValueError(msg)
        self.ticks_per_pipe = ticks_per_pipe
        self.queue: list[Pipe] = []

    def initialise(self) -> None:
        super().initialise()
        pipeline = self.world.target_pipeline
        self.queue = list(pipeline.pipes) if pipeline is not None else []

    def start(self) -> Status | None:
        if not self.queue:
            return self.fail("Task FAILED - pipeline structure unknown")
        return None

    def done(self) -> bool:
        if self.queue and self.elapsed % self.ticks_per_pipe == 0:
            pipe = self.queue.pop(0)
            damage = self.world.inspect_pipe(pipe)
            if damage is None:
                self.log(f"No damage marker on the {pipe.side} pipe.")
            else:
                self.log(f"Damage marker found on the {pipe.side} pipe: {damage.width_cm:g} x {damage.height_cm:g} cm.")
        return not self.queue

    def finish(self) -> Status:
        if self.world.damaged_pipe is None:
            return self.fail("Task FAILED - no damage marker on the yellow pipes")
        self.memory.damaged_pipe_found = True
        return Status.SUCCESS


class CheckDamagedPipeKnown(RamiCondition):
    """``rami.check_damaged_pipe_known``: the damaged pipe of the pipeline was found."""

    message = "Task FAILED - damaged pipe unknown"

    def holds(self) -> bool:
        return self.world.damaged_pipe is not None


class CloseValve(RamiStep):
    """``rami.close_valve``: grab the valve of the damaged pipe and turn it off."""

    writes = ("valve_closed",)

    def start(self) -> Status | None:
        if self.world.valve_closed:
            self.log("Valve already closed.")
            self.memory.valve_closed = True
            return Status.SUCCESS
        self.log("Valve grabbed, turning it off.")
        return None

    def finish(self) -> Status:
        if not self.world.turn_valve():
            return self.fail("Task FAILED - valve stuck, it cannot be turned")
        self.memory.valve_closed = True
        self.log("Valve closed.")
        return Status.SUCCESS


class TouchRing(RamiStep):
    """``rami.touch_ring``: get in contact with the ring on the damaged pipe."""

    writes = ("ring",)

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 2) -> None:
        super().__init__(name, context, ticks=ticks)

    def start(self) -> Status | None:
        if self.world.ring == "grabbed":
            self.log("Ring already grabbed.")
            return Status.SUCCESS
        return None

    def finish(self) -> Status:
        self.world.touch_ring()
        self.memory.ring = self.world.ring
        self.log("In contact with the ring.")
        return Status.SUCCESS


class PullRing(RamiStep):
    """``rami.pull_ring``: remove the ring from its housing."""

    writes = ("ring",)

    def start(self) -> Status | None:
        if self.world.ring == "grabbed":
            return Status.SUCCESS
        return None

    def finish(self) -> Status:
        if not self.world.pull_ring():
            return self.fail("Task FAILED - ring stuck in its housing")
        self.memory.ring = "grabbed"
        self.log("Ring removed from its housing.")
        return Status.SUCCESS


# --------------------------------------------------------------------------- TBM-2: main pipe


class FindMainPipe(RamiStep):
    """``rami.find_main_pipe``: survey for the main pipe and go to its near end."""

    writes = ("main_pipe_found",)

    def start(self) -> Status | None:
        self.log("Survey for the main pipe is underway.")
        return None

    def finish(self) -> Status:
        main_pipe = self.world.search_main_pipe()
        if main_pipe is None:
            return self.fail("Task FAILED - main pipe not found")
        self.memory.main_pipe_found = True
        self.log(f"Main pipe found, one end at {describe(main_pipe.end)}.")
        return Status.SUCCESS


class FollowMainPipe(RamiStep):
    """``rami.follow_main_pipe``: follow the main pipe at cruise speed and read its coloured markers."""

    writes = ("main_pipe_markers_found",)

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 2) -> None:
        super().__init__(name, context, ticks=ticks)
        self.duration = 0.0

    def start(self) -> Status | None:
        if self.world.main_pipe is None:
            return self.fail("Task FAILED - main pipe not found")
        self.duration = self.world.main_pipe_length() / self.world.scenario.vehicle.speed
        self.log(f"Following the main pipe ({self.world.main_pipe_length():.1f} m).")
        return None

    def done(self) -> bool:
        return self.mission_time() >= self.duration

    def finish(self) -> Status:
        markers = self.world.follow_main_pipe()
        for marker in markers:
            self.log(f"{marker.colour.capitalize()} marker found {marker.at:g} m along the main pipe.")
        self.memory.main_pipe_markers_found = bool(markers)
        if not markers:
            self.log("No markers found on the main pipe.")
        return Status.SUCCESS


# --------------------------------------------------------------------------- surface and memory


class Surface(RamiStep):
    """``rami.surface``: rise at the ascent rate until the depth is zero (with the ring, if grabbed)."""

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 2) -> None:
        super().__init__(name, context, ticks=ticks)
        self.start_depth = 0.0

    def start(self) -> Status | None:
        self.start_depth = self.world.depth
        if self.start_depth <= 0:
            self.log("Already at the surface.")
            return Status.SUCCESS
        self.log(f"Surfacing from {self.start_depth:.1f} m.")
        return None

    def done(self) -> bool:
        # Depth follows mission time, so the ascent takes as long however fast the ticks come.
        target = max(0.0, self.start_depth - self.world.scenario.vehicle.ascent_rate * self.mission_time())
        return self.world.ascend(self.world.depth - target) <= 0

    def finish(self) -> Status:
        self.log("At the surface with the ring." if self.world.ring_on_board else "At the surface.")
        return Status.SUCCESS

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID and self.elapsed > 0 and self.world.depth > 0:
            self.log(f"Surfacing interrupted at {self.world.depth:.1f} m.", "WARN")


class ClearMemory(RamiStep):
    """``rami.clear_memory``: forget the mission's knowledge and reset every memory field."""

    writes = MEMORY_FIELDS

    def __init__(self, name: str, context: LeafContext, *, ticks: int = 1) -> None:
        super().__init__(name, context, ticks=ticks)

    def finish(self) -> Status:
        self.world.clear_knowledge()
        for field, value in self.context.memory_defaults.items():
            if field in MEMORY_FIELDS:
                self.memory.set(field, list(value) if isinstance(value, list) else value, overwrite=True)
        self.log("Mission memory cleared.")
        return Status.SUCCESS


BEHAVIOURS: dict[str, type[py_trees.behaviour.Behaviour]] = {
    "rami.acquire_target": AcquireTarget,
    "rami.compute_path_to_waypoint": ComputePathToWaypoint,
    "rami.follow_path": FollowPath,
    "rami.check_gate_known": CheckGateKnown,
    "rami.check_gate_incomplete": CheckGateIncomplete,
    "rami.search_yellow_buoy": SearchYellowBuoy,
    "rami.report_gate": ReportGate,
    "rami.compute_crossing_path": ComputeCrossingPath,
    "rami.survey": Survey,
    "rami.check_potential_buoys": CheckPotentialBuoys,
    "rami.map_area": MapArea,
    "rami.find_given_pipeline": FindGivenPipeline,
    "rami.check_pipeline_known": CheckPipelineKnown,
    "rami.inspect_pipes": InspectPipes,
    "rami.check_damaged_pipe_known": CheckDamagedPipeKnown,
    "rami.close_valve": CloseValve,
    "rami.touch_ring": TouchRing,
    "rami.pull_ring": PullRing,
    "rami.find_main_pipe": FindMainPipe,
    "rami.follow_main_pipe": FollowMainPipe,
    "rami.surface": Surface,
    "rami.clear_memory": ClearMemory,
}
"""Every rami_poc leaf by registered name."""


def register(register_behaviour: RegisterBehaviour) -> None:
    """Register every ``rami.*`` leaf."""
    for name, factory in BEHAVIOURS.items():
        register_behaviour(name, factory)


__all__ = ["BEHAVIOURS", "COLOUR_MOVES", "MEMORY_FIELDS", "RamiCondition", "RamiStep", "register"]
