"""The manager's side of the ROS 1 link: SIMM-style start messages out, status, log lines and objects in.

Callbacks run on rospy's threads and only record what arrived (under one lock); ``wait`` polls that record
from the manager's thread. Mission ids are fresh per start, so a status is matched to its mission exactly and a
status for an id this link never sent is ignored and noted.
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from mmframework.link.errors import LinkError, LinkSpecError
from mmframework.link.protocol import FinalState, MissionOutcome, MissionStart
from mmframework.link.spec import LinkSpec
from mmframework.logs.levels import Level
from mmframework.logs.mission_events import MissionEvent

from .env import require_master, require_rospy
from .messages import message_class

POLL_S = 0.005
LOG_GRACE_S = 0.15
"""After the final status, how long log lines of the mission may still arrive (they travel on another topic)."""

_ROS_LEVELS: dict[int, Level] = {1: "DEBUG", 2: "INFO", 4: "WARN", 8: "ERROR", 16: "FATAL"}


@dataclass
class _Mission:
    start: MissionStart
    running_at: float | None = None
    final: tuple[FinalState, str] | None = None
    final_at: float | None = None
    events: list[MissionEvent] = field(default_factory=list)
    objects: dict[str, Any] = field(default_factory=dict)


def _stamp_ns(msg: Any) -> int:
    header = getattr(msg, "header", None)
    stamp = getattr(header, "stamp", None)
    return int(stamp.to_nsec()) if stamp is not None else time.time_ns()


class Ros1MissionLink:
    """A ``MissionLink`` over a ROS 1 master (``ROS_MASTER_URI``).

    Args:
        link_spec: the vehicle's link file.
        node_name: base name of this manager's node (made unique per process).
    """

    def __init__(self, link_spec: LinkSpec, node_name: str = "mmf_manager") -> None:
        self.link_spec = link_spec
        self.node_name = node_name
        self._lock = threading.Lock()
        self._current: _Mission | None = None
        self._known_ids: set[int] = set()
        self._notes: list[str] = []
        self._last_heartbeat: float | None = None
        self._next_id = int(time.time() * 1000) % 2_000_000_000
        self._publisher: Any = None
        self._start_cls: Any = None
        self._opened = False

    # ------------------------------------------------------------------ connection

    def _cls(self, type_name: str) -> Any:
        dirs = (self.link_spec.messages_dir,) if self.link_spec.messages_dir is not None else ()
        return message_class(type_name, dirs)

    def open(self) -> None:
        """Check the master, refuse when another manager already drives the vehicle, then subscribe."""
        require_rospy()
        uri = require_master()
        import rosgraph
        import rospy
        from rosgraph_msgs.msg import Log

        spec = self.link_spec.file
        publishers, _, _ = rosgraph.Master("/mmf_probe").getSystemState()
        others = [nodes for topic, nodes in publishers if topic == spec.start.topic and nodes]
        if others:
            msg = (
                f"another manager already drives this vehicle: {', '.join(others[0])} publishes {spec.start.topic} "
                f"on ROS_MASTER_URI={uri}; stop it first (one manager per vehicle)"
            )
            raise LinkError(msg)
        self._start_cls = self._cls(spec.start.type)
        status_cls = self._cls(spec.status.type)
        rospy.init_node(f"{self.node_name}_{os.getpid()}", disable_signals=True, disable_rosout=False)
        self._publisher = rospy.Publisher(spec.start.topic, self._start_cls, queue_size=10, latch=False)
        rospy.Subscriber(spec.status.topic, status_cls, self._on_status, queue_size=100)
        rospy.Subscriber(spec.log.topic, Log, self._on_log, queue_size=1000)
        rospy.Subscriber(spec.heartbeat.topic, self._cls(spec.heartbeat.type), self._on_heartbeat, queue_size=10)
        if spec.objects is not None:
            rospy.Subscriber(spec.objects.topic, self._cls(spec.objects.type), self._on_objects, queue_size=100)
        self._opened = True

    def close(self) -> None:
        """Shut the node down."""
        if self._opened:
            import rospy

            rospy.signal_shutdown("manager closed")
            self._opened = False

    def notes(self) -> list[str]:
        """Notes since the last call (e.g. statuses for unknown mission ids)."""
        with self._lock:
            notes, self._notes = self._notes, []
        return notes

    # ------------------------------------------------------------------ callbacks (rospy threads)

    def _on_heartbeat(self, _msg: Any) -> None:
        self._last_heartbeat = time.monotonic()

    def _on_status(self, msg: Any) -> None:
        now = time.monotonic()
        spec = self.link_spec.file.status
        mission_id = int(getattr(msg, spec.id_field))
        state = str(getattr(msg, spec.state_field))
        reason = str(getattr(msg, spec.reason_field)) if spec.reason_field else ""
        with self._lock:
            current = self._current
            if current is None or current.start.mission_id != mission_id:
                if mission_id not in self._known_ids:
                    tag = getattr(msg, spec.tag_field) if spec.tag_field else "?"
                    self._notes.append(f"ignored a status for unknown mission id {mission_id} ({tag!r}, {state})")
                return
            if state in spec.running:
                current.running_at = current.running_at or now
            elif state in spec.success:
                current.final, current.final_at = ("SUCCESS", ""), now
            elif state in spec.failure:
                current.final, current.final_at = ("FAILURE", reason), now
            elif state in spec.aborted:
                current.final, current.final_at = ("ABORTED", reason), now
            else:
                self._notes.append(f"mission {mission_id}: status {state!r} is none the link file declares; ignored")

    def _on_log(self, msg: Any) -> None:
        nodes = self.link_spec.file.log.nodes
        if nodes is not None and msg.name not in nodes:
            return
        event = MissionEvent(_stamp_ns(msg), _ROS_LEVELS.get(int(msg.level), "INFO"), msg.name, msg.msg, "/rosout")
        with self._lock:
            if self._current is not None:
                self._current.events.append(event)

    def _on_objects(self, msg: Any) -> None:
        spec = self.link_spec.file.objects
        assert spec is not None
        values = {memory: list(getattr(msg, attr)) for memory, attr in spec.memory.items()}
        with self._lock:
            if self._current is not None:
                self._current.objects = values

    # ------------------------------------------------------------------ missions

    def _message(self, fields: Mapping[str, Any], mission_id: int) -> Any:
        import rospy

        msg = self._start_cls()
        start = self.link_spec.file.start
        for name, value in {**fields, start.id_field: mission_id}.items():
            if name not in self._start_cls.__slots__:
                known = ", ".join(s for s in self._start_cls.__slots__ if s != "header")
                raise LinkSpecError(f"{self.link_spec.path}: {start.type} has no field {name!r} (fields: {known})")
            setattr(msg, name, value)
        if "header" in self._start_cls.__slots__:
            msg.header.stamp = rospy.Time.now()
        return msg

    def _wait_for_vehicle(self) -> bool:
        deadline = time.monotonic() + self.link_spec.file.timeouts.start_s
        while self._publisher.get_num_connections() == 0:
            if time.monotonic() > deadline:
                return False
            time.sleep(POLL_S)
        return True

    def start(self, tag: str, fields: Mapping[str, Any]) -> MissionStart:
        """Publish the start message of ``tag`` with a fresh mission id."""
        self._next_id += 1
        mission_id = self._next_id
        subscribed = self._wait_for_vehicle()
        msg = self._message(fields, mission_id)
        start = MissionStart(mission_id, tag, time.monotonic())
        with self._lock:
            self._known_ids.add(mission_id)
            self._current = _Mission(start)
            if not subscribed:
                self._current.final = ("FAILURE", f"no vehicle subscribes to {self.link_spec.file.start.topic}")
                self._current.final_at = start.sent
                return start
        self._publisher.publish(msg)
        return start

    def stop(self, reason: str) -> None:
        """Publish the stop message."""
        self._next_id += 1
        self._known_ids.add(self._next_id)
        fields = dict(self.link_spec.file.start.stop_fields)
        tag_field = self.link_spec.file.start.tag_field
        if tag_field is not None:
            fields[tag_field] = "stop"
        if self._wait_for_vehicle():
            self._publisher.publish(self._message(fields, self._next_id))

    def wait(self, start: MissionStart, should_stop: Callable[[], bool]) -> MissionOutcome:
        """Poll until the final status (and the log lines behind it), a lost link or no start."""
        timeouts = self.link_spec.file.timeouts
        heartbeat = self.link_spec.file.heartbeat.topic
        stop_sent = False
        while True:
            now = time.monotonic()
            with self._lock:
                mission = self._current
                assert mission is not None and mission.start is start
                final, final_at, running_at = mission.final, mission.final_at, mission.running_at
            if final is not None and final_at is not None:
                if now - final_at >= LOG_GRACE_S or running_at is None:
                    return self._outcome(mission, final[0], final[1])
            elif should_stop() and not stop_sent:
                self.stop("stop requested by the operator")
                stop_sent = True
            elif running_at is None and now - start.sent > timeouts.start_s:
                reason = f"the vehicle did not start mission '{start.tag}' within {timeouts.start_s:.1f} s"
                return self._outcome(mission, "FAILURE", reason, lost=True)
            else:
                last = self._last_heartbeat
                if now - max(last or start.sent, start.sent) > timeouts.link_lost_s:
                    reason = f"Link to the vehicle lost: nothing on {heartbeat} for {timeouts.link_lost_s:.1f} s"
                    return self._outcome(mission, "FAILURE", reason, lost=True)
            time.sleep(POLL_S)

    def _outcome(self, mission: _Mission, state: FinalState, reason: str, *, lost: bool = False) -> MissionOutcome:
        with self._lock:
            self._current = None
            events = sorted(mission.events, key=lambda e: e.time_ns)
            latency = mission.running_at - mission.start.sent if mission.running_at is not None else None
            return MissionOutcome(state, reason, tuple(events), dict(mission.objects), latency, lost)
