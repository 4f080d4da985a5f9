"""The zeno_ros world: simulator, missions file, the running mission, mission objects and the bag recorder.

Behaviours reach it as ``context.world``. It is what ``make_world`` returns and what ``mmf send``
dispatches missions on.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from .errors import ZenoError
from .journal import ActiveMission, Mark, mark_from_json, mission_from_json, mission_to_json
from .live import SinkRecorder, live_objects, world_shapes
from .missions import MissionsConfig, MissionsFile
from .objects import FoundBuoy, MissionObjects
from .recorder import BagRecorder, NullRecorder, Recorder
from .sim.geodesy import NE, GeoPoint
from .sim.guidance import GuidancePlan
from .sim.scenario import Scenario, load_scenario
from .sim.simulator import RunReport, Simulator, TrackPoint
from .simm import MissionType, SetInfoMissionManager

if TYPE_CHECKING:
    from mmframework.link.live import Shape, VehicleSink
    from mmframework.logs.mission_events import BagFormat

BT_NODE = "/bt_manager"
GUIDANCE_NODE = "/guidance_manager"
PERCEPTION_NODE = "/perception"

DEFAULT_STEPS_PER_TICK = 40
"""Simulation steps a behaviour runs per tree tick (2 s of mission time at the default 0.05 s step)."""


class WorldClock:
    """The executor's mission clock: simulated seconds (``MissionClock`` protocol)."""

    def __init__(self, simulator: Simulator) -> None:
        """Read time from ``simulator``."""
        self._simulator = simulator

    def now(self) -> float:
        """Simulated seconds since the world was made."""
        return self._simulator.time


class ZenoWorld:
    """Everything the zeno.* behaviours act on.

    Attributes:
        scenario: the world layout.
        sim: the simulator (vehicle, guidance, path follower, perception).
        missions: the missions file, re-read at every dispatch.
        objects: the mission-objects record (buoys found so far).
        mission: the mission being run, or the last one.
        history: every mission dispatched, in order.
        marks: goals, survey areas and computed points, for plots.
        clock: the mission clock the executor uses.
        steps_per_tick: simulation steps a behaviour advances per tick.
    """

    def __init__(
        self,
        scenario: Scenario,
        missions: MissionsFile | None = None,
        *,
        realtime: bool = False,
        steps_per_tick: int = DEFAULT_STEPS_PER_TICK,
    ) -> None:
        """Create a world with the vehicle at the scenario's start.

        Args:
            scenario: the world layout.
            missions: the missions file (the default one when None).
            realtime: pace the simulator to wall time, for watching.
            steps_per_tick: simulation steps per tree tick.
        """
        if steps_per_tick < 1:
            msg = f"steps_per_tick must be at least 1, got {steps_per_tick}"
            raise ValueError(msg)
        self.scenario = scenario
        self.sim = Simulator(scenario, realtime=realtime)
        self.missions = missions if missions is not None else MissionsFile()
        self.objects = MissionObjects()
        self.mission: ActiveMission | None = None
        self.history: list[ActiveMission] = []
        self.marks: list[Mark] = []
        self.clock = WorldClock(self.sim)
        self.steps_per_tick = steps_per_tick
        self.recorder: Recorder = NullRecorder()
        self._bag: BagRecorder | None = None
        self._queue_position = 0
        self._stop_requested = False
        self._live: VehicleSink | None = None
        self._incoming: tuple[str, SetInfoMissionManager] | None = None

    # ------------------------------------------------------------------ missions file

    def reload(self) -> MissionsConfig:
        """Re-read the missions file; an invalid edit leaves the last good one (see ``missions.last_error``)."""
        return self.missions.reload()

    def expand(self, tags: list[str]) -> list[str]:
        """Reload the missions file and expand aliases ("make move A" to its per-colour moves)."""
        return self.reload().expand(tags)

    @property
    def config_problem(self) -> str | None:
        """The last invalid missions-file edit, ignored in favour of the last good file; None when fine."""
        error = self.missions.last_error
        return str(error) if error is not None else None

    def is_stop(self, tag: str) -> bool:
        """Whether ``tag`` is a stop message (it triggers no tree)."""
        return self.missions.current.is_stop(tag)

    # ------------------------------------------------------------------ mission lifecycle

    def new_queue(self) -> None:
        """Start numbering missions from 1 again (a new command's queue)."""
        self._queue_position = 0

    def begin_mission(self, tag: str) -> ActiveMission:
        """Reload the missions file, resolve ``tag`` and reset the guidance for a new mission.

        Raises:
            UnknownMissionError: the tag is not a mission in the file.
            ZenoError: the tag is a stop message (it has no tree).
        """
        incoming, self._incoming = self._incoming, None
        simm = incoming[1] if incoming is not None and incoming[0] == tag else self.reload().resolve(tag)
        if simm.mission_tag is MissionType.STOP:
            msg = f"{tag!r} is a stop message: dispatch it with stop(), it runs no tree"
            raise ZenoError(msg)
        self.sim.stop()
        self._stop_requested = False
        self._queue_position += 1
        mission = ActiveMission(tag, simm, self._queue_position, self.sim.time)
        self.mission = mission
        self.history.append(mission)
        self._status(mission)
        return mission

    def require_mission(self) -> ActiveMission:
        """The running mission.

        Raises:
            ZenoError: no mission was started (the tree lacks ``zeno.start_mission``).
        """
        if self.mission is None or self.mission.status != "RUNNING":
            msg = "no running mission: a zeno tree must begin with zeno.start_mission"
            raise ZenoError(msg)
        return self.mission

    def note_problem(self, text: str) -> None:
        """Remember ``text`` as the reason the running mission may fail."""
        if self.mission is not None and self.mission.status == "RUNNING":
            self.mission.reason = text

    def end_mission(self, status: Literal["SUCCESS", "FAILURE"]) -> None:
        """Close the running mission with ``status`` and record it."""
        mission = self.mission
        if mission is None or mission.status != "RUNNING":
            return
        self.sim.stop()
        mission.status = status
        if status == "SUCCESS":
            mission.reason = ""
        mission.finished = self.sim.time
        self._status(mission)

    def stop(self, reason: str = "stop requested") -> bool:
        """The stop message: stop the guidance and declare the running mission aborted.

        Returns:
            Whether a mission was running (and is now ABORTED).
        """
        self.sim.stop()
        self.log("INFO", "Stop received - guidance stopped.", BT_NODE)
        mission = self.mission
        if mission is None or mission.status != "RUNNING":
            # Nothing to abort; a flag left set would abort the next mission before its first tick.
            return False
        self._stop_requested = True
        mission.status = "ABORTED"
        mission.reason = reason
        mission.finished = self.sim.time
        self.log("WARN", "Mission aborted.", BT_NODE)
        self._status(mission)
        return True

    def stop_requested(self) -> bool:
        """True after :meth:`stop` aborted a mission, until the next one begins (the executor's ``should_stop``)."""
        return self._stop_requested

    def _status(self, mission: ActiveMission) -> None:
        if self._live is not None:  # objects first: a manager reading the final status has them already
            self._live.objects(self.sim.time, mission.tag, mission.simm.mission_id, live_objects(self))
        self.recorder.mission_status(
            self.sim.time, mission.tag, mission.simm.mission_id, mission.status, mission.reason, self.objects.colors()
        )

    # ------------------------------------------------------------------ served live (LiveWorld)

    def attach(self, sink: VehicleSink | None) -> None:
        """Send logs, statuses, objects and odometry to a live sink (``mmf vehicle zeno_ros --ros``)."""
        self._live = sink
        self.recorder = SinkRecorder(sink) if sink is not None else NullRecorder()

    def accept_start(self, tag: str, fields: Mapping[str, Any]) -> None:
        """The next mission of ``tag`` runs the SIMM message received, not the missions file's row.

        Raises:
            ZenoError: the fields are not a valid SIMM message.
        """
        from pydantic import ValidationError

        try:
            simm = SetInfoMissionManager.model_validate(dict(fields))
        except ValidationError as exc:
            first = exc.errors()[0]
            msg = f"SIMM for {tag!r}: {'.'.join(map(str, first['loc']))}: {first['msg']}"
            raise ZenoError(msg) from None
        self._incoming = (tag, simm)

    def publish_state(self) -> None:
        """Send the current odometry to the live sink."""
        if self._live is not None:
            s = self.sim.state
            self._live.odometry(self.sim.time, s.north, s.east, s.yaw, s.speed, s.yaw_rate)

    def shapes(self) -> list[Shape]:
        """The map for RViz."""
        return world_shapes(self)

    def set_pace(self, speed: float) -> None:
        """Simulated seconds per wall second; 0 runs as fast as possible."""
        self.sim.realtime = speed > 0
        if speed > 0:
            self.sim.speed = speed

    def adopt_memory(self, values: Mapping[str, Any]) -> None:
        """Follow a memory changed outside the tasks (the executor calls this before every task).

        Buoys whose colour the memory's ``buoys_found`` no longer lists are forgotten (e.g. the operator
        cleared the memory); colours the memory lists but the world never saw stay unknown, since the
        world has no position for them.
        """
        colors = values.get("buoys_found")
        if isinstance(colors, list):
            # Perception must see them again, or a new search could never find them.
            self.sim.perception.forget(self.objects.keep_colors(set(map(str, colors))))

    def snapshot(self) -> dict[str, Any]:
        """The vehicle's pose, the buoys found and what the missions did, as JSON (saved beside the memory).

        The memory holds the colours found but not where the buoys are; without this a resumed
        session's "make move" would search again for buoys the memory says were found. The missions,
        their marks and the track are kept for the plot of a resumed session.
        """
        state = self.sim.state
        return {
            "time": self.sim.time,
            "pose": {"north": state.north, "east": state.east, "yaw": state.yaw},
            "found": [asdict(b) for b in self.objects.found],
            "history": [mission_to_json(m) for m in self.history],
            "marks": [asdict(m) for m in self.marks],
            "track": [[p.time, p.north, p.east, p.yaw] for p in self.sim.track],
        }

    def restore(self, state: Mapping[str, Any]) -> None:
        """Take back a ``snapshot`` (``mmf run --resume``): the pose, the clock, the buoys found and the missions.

        Buoys the scenario does not have (the session was saved over another scenario) are left out. A
        snapshot saved before the missions and the track were kept restores without them. The missions
        come back as history only: none of them is running in the resumed world.
        """
        pose = state["pose"]
        self.sim.place(float(pose["north"]), float(pose["east"]), float(pose["yaw"]), float(state["time"]))
        track = [TrackPoint(*map(float, point)) for point in state.get("track", [])]
        if track:  # it ends where the vehicle was placed; the sample place() took would repeat that
            self.sim.track = track
        self.history = [mission_from_json(item) for item in state.get("history", [])]
        self.marks = [mark_from_json(item) for item in state.get("marks", [])]
        known = {b.id for b in self.scenario.all_buoys}
        self.objects.clear()
        for item in state["found"]:
            if item["id"] in known:
                self.objects.add(FoundBuoy(**{**item, "position": NE(**item["position"])}))
        self.sim.perception.forget()
        self.sim.perception.mark_seen(b.id for b in self.objects.found)

    # ------------------------------------------------------------------ geometry and guidance

    def to_local(self, simm: SetInfoMissionManager) -> NE:
        """The SIMM's coordinates in the local frame."""
        return self.scenario.frame.to_local(GeoPoint(simm.latitude, simm.longitude))

    def to_geo(self, point: NE) -> GeoPoint:
        """A local point as latitude and longitude."""
        return self.scenario.frame.to_geo(point)

    def final_yaw(self, simm: SetInfoMissionManager) -> float | None:
        """The SIMM's yaw in radians when ``use_yaw`` is set."""
        return math.radians(simm.yaw) if simm.use_yaw else None

    def execute(self, plan: GuidancePlan, mark: Mark) -> NE | None:
        """Hand ``plan`` to the guidance unless it leaves the safe area.

        Returns:
            The first point outside the safe area (nothing is executed), or None.
        """
        outside = self.scenario.safe_area.first_outside(plan.waypoints)
        if outside is not None:
            return outside
        self.sim.execute(plan)
        self.marks.append(mark)
        return None

    def advance(self, max_steps: int | None = None) -> tuple[RunReport, list[FoundBuoy]]:
        """Run the simulator for one tick (or ``max_steps``) and record the buoys recognised.

        Returns:
            The run report and the buoys newly added to the mission objects.
        """
        report = self.sim.run(self.steps_per_tick if max_steps is None else max_steps)
        tag = self.mission.tag if self.mission is not None else ""
        added: list[FoundBuoy] = []
        for detection in report.detections:
            buoy = FoundBuoy(detection.buoy.id, detection.buoy.color, detection.position, detection.time, tag)
            if self.objects.add(buoy):
                added.append(buoy)
        if added and self._live is not None and self.mission is not None:
            self._live.objects(self.sim.time, tag, self.mission.simm.mission_id, live_objects(self))
        return report, added

    # ------------------------------------------------------------------ logs

    def log(self, level: str, text: str, node: str = BT_NODE) -> None:
        """Record a ``/rosout`` line at the current simulated time."""
        self.recorder.log(self.sim.time, level, node, text)

    def record(self, path: Path, format: BagFormat = "ros2-mcap") -> None:
        """Start recording ``/rosout``, ``/odom`` and ``/mission_status`` to a new bag at ``path``.

        Raises:
            ZenoError: already recording.
            BagError: the bag cannot be created.
        """
        if self._bag is not None:
            msg = f"already recording to {self._bag.writer.path}"
            raise ZenoError(msg)
        bag = BagRecorder(path, format)
        self._bag = bag
        self.recorder = bag
        self.sim.odometry_sinks.append(bag.odometry)
        bag.odometry(self.sim.time, self.sim.state)

    def close_recording(self, *, discard: bool = False) -> Path | None:
        """Finish (or discard) the bag; returns its path, None when nothing was recorded or it was discarded."""
        bag, self._bag = self._bag, None
        if bag is None:
            return None
        self.recorder = NullRecorder()
        self.sim.odometry_sinks.remove(bag.odometry)
        if discard:
            bag.abort()
            return None
        return bag.close()

    # ------------------------------------------------------------------ pictures and pacing

    @property
    def realtime(self) -> bool:
        """Whether the simulator is paced to wall time (for watching)."""
        return self.sim.realtime

    @realtime.setter
    def realtime(self, value: bool) -> None:
        self.sim.realtime = value

    def plot(self, path: Path) -> Path:
        """Draw the mission map to a PNG (see ``plot_mission``)."""
        from .plot import plot_mission

        return plot_mission(self, path)


def make_zeno_world(
    scenario: Path | None = None,
    *,
    seed: int = 0,
    missions: Path | None = None,
    realtime: bool = False,
) -> ZenoWorld:
    """A world from a scenario file (the bundled one when None) and a missions file (the default when None).

    Raises:
        ScenarioError: the scenario does not load.
    """
    return ZenoWorld(load_scenario(scenario, seed=seed), MissionsFile(missions), realtime=realtime)
