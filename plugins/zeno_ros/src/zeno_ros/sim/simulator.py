"""The simulator loop: a fixed time step, no wall-clock sleeps unless ``realtime`` paces it for watching."""

from __future__ import annotations

import time as _time
from collections.abc import Callable
from dataclasses import dataclass

from .follower import FollowerSettings, PathFollower
from .guidance import GuidanceManager, GuidancePlan
from .perception import Detection, Perception
from .scenario import Scenario
from .vehicle import VehicleState, ZenoVehicle

OdometrySink = Callable[[float, VehicleState], None]


@dataclass(frozen=True, slots=True)
class TrackPoint:
    """One sample of the vehicle's track, for plots."""

    time: float
    north: float
    east: float
    yaw: float


@dataclass(frozen=True, slots=True)
class RunReport:
    """What happened during one call to :meth:`Simulator.run`.

    Attributes:
        steps: steps simulated.
        detections: buoys recognised for the first time, in order.
        done: whether the guidance plan is complete (or there was none).
    """

    steps: int
    detections: tuple[Detection, ...]
    done: bool


class Simulator:
    """Vehicle, guidance, path follower and perception advanced together with a fixed step."""

    def __init__(
        self,
        scenario: Scenario,
        *,
        realtime: bool = False,
        odometry_period: float = 0.1,
        track_period: float = 0.5,
    ) -> None:
        """Create a simulator with the vehicle at the scenario's start pose.

        Args:
            scenario: the world.
            realtime: sleep so that simulated time advances no faster than wall time.
            odometry_period: simulated seconds between odometry samples sent to the sinks.
            track_period: simulated seconds between track samples kept for plots.
        """
        self.scenario = scenario
        self.dt = scenario.time_step
        self.realtime = realtime
        self.speed = 1.0
        """With ``realtime``: simulated seconds per wall second (a live vehicle side run faster for tests)."""
        self.steps = 0
        start = scenario.start
        self.vehicle = ZenoVehicle(scenario.limits, VehicleState(start.north, start.east, start.yaw))
        self.follower = PathFollower(FollowerSettings(acceptance_radius=scenario.acceptance_radius))
        self.guidance = GuidanceManager(scenario.survey_spacing)
        self.perception = Perception(scenario.perception, scenario.all_buoys)
        self.plan: GuidancePlan | None = None
        self.track: list[TrackPoint] = []
        self.odometry_sinks: list[OdometrySink] = []
        self._odometry_every = max(1, round(odometry_period / self.dt))
        self._track_every = max(1, round(track_period / self.dt))
        self._wall_anchor: tuple[float, float] | None = None
        self._sample()

    @property
    def time(self) -> float:
        """Simulated seconds since the start (a step count times the step, so it never drifts)."""
        return self.steps * self.dt

    @property
    def state(self) -> VehicleState:
        """The vehicle's current state."""
        return self.vehicle.state

    @property
    def busy(self) -> bool:
        """Whether a guidance plan is still being followed."""
        return not self.follower.done

    def execute(self, plan: GuidancePlan) -> None:
        """Hand ``plan`` to the path follower, replacing any current one."""
        self.plan = plan
        self.follower.follow(plan.waypoints, plan.final_yaw)

    def stop(self) -> None:
        """Drop the current plan and hold still (the stop command)."""
        self.plan = None
        self.follower.clear()
        self.vehicle.stop()

    def place(self, north: float, east: float, yaw: float, time: float) -> None:
        """Put the vehicle at rest at this pose and the clock at ``time`` s (a resumed session)."""
        self.stop()
        state = self.vehicle.state  # changed in place: sinks and the follower read the same object
        state.north, state.east, state.yaw = north, east, yaw
        self.steps = max(self.steps, round(time / self.dt))  # the mission clock never runs backwards
        self._sample()

    def run(self, max_steps: int, *, stop_on_detection: bool = True) -> RunReport:
        """Advance up to ``max_steps`` steps, returning early when the plan ends or a buoy is recognised.

        Args:
            max_steps: step budget of this call.
            stop_on_detection: return right after the step that recognised a buoy, so behaviours react
                where it happened rather than at the end of the batch.
        """
        detections: list[Detection] = []
        follower, vehicle, perception, dt = self.follower, self.vehicle, self.perception, self.dt
        state = vehicle.state
        steps = 0
        while steps < max_steps and not follower.done:
            vehicle.control(follower.error(state), dt)
            self.steps += 1
            steps += 1
            now = self.steps * dt
            if self.steps % self._odometry_every == 0:
                for sink in self.odometry_sinks:
                    sink(now, state)
            if self.steps % self._track_every == 0:
                self._sample()
            if self.realtime:
                self._pace()
            found = perception.observe(state, now)
            if found:
                detections.extend(found)
                if stop_on_detection:
                    break
        if follower.done:
            vehicle.stop()
        return RunReport(steps, tuple(detections), follower.done)

    def _sample(self) -> None:
        s = self.vehicle.state
        self.track.append(TrackPoint(self.time, s.north, s.east, s.yaw))

    def _pace(self) -> None:
        now = _time.perf_counter()
        speed = self.speed
        if self._wall_anchor is None or now - self._wall_anchor[0] > 1.0 + (self.time - self._wall_anchor[1]) / speed:
            # First call, or the caller paused (e.g. between missions): re-anchor instead of racing.
            self._wall_anchor = (now, self.time)
        wall_start, sim_start = self._wall_anchor
        ahead = (self.time - sim_start) / speed - (now - wall_start)
        if ahead > 0:
            _time.sleep(ahead)
