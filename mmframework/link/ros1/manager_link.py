"""The manager's side of a ROS 1 topic link: start messages out; statuses, log lines and objects in.

Callbacks run on rospy's threads and only record what arrived (``MissionTracker``); ``wait`` polls that record
from the manager's thread. With an id field, mission ids are fresh per start, so a status is matched to its
mission exactly and a status for an id this link never sent is ignored and noted; without one, a start is
matched to the next status that names its tag. Giving up on a start sends the cancel (or the stop) message
the link file declares, and the tracker reports UNKNOWN unless the vehicle confirms.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from typing import Any

from mmframework.link.errors import LinkSpecError
from mmframework.link.protocol import MissionOutcome, MissionStart
from mmframework.link.spec import LinkSpec, TopicLinkFile
from mmframework.link.status import read_status
from mmframework.link.tracker import POLL_S, MissionRecord

from .env import require_master, require_rospy
from .graph import claim_vehicle, subscribers_of
from .link_base import Ros1LinkBase


class Ros1MissionLink(Ros1LinkBase):
    """A ``MissionLink`` over ROS 1 topics (``transport: ros1``) through ``ROS_MASTER_URI``.

    Args:
        link_spec: the vehicle's link file.
        node_name: base name of this manager's node (made unique per process).
    """

    def __init__(self, link_spec: LinkSpec, node_name: str = "mmf_manager") -> None:
        if not isinstance(link_spec.file, TopicLinkFile):
            raise LinkSpecError(f"{link_spec.path}: a topic link needs transport: ros1")
        super().__init__(link_spec, node_name)
        self.file: TopicLinkFile = link_spec.file
        self._known_ids: set[int] = set()
        self._sent_name = ""  # what a status names the mission in flight by (its tag, or the echoed field)
        echoed = self.file.status.echoes_field
        self._names = {str(fields.get(echoed, tag)) if echoed else tag for tag, fields in link_spec.table.items()}
        self._no_subscriber_since: float | None = None
        self._next_id = int(time.time() * 1000) % 2_000_000_000
        self._publisher: Any = None
        self._start_cls: Any = None

    # ------------------------------------------------------------------ connection

    def open(self) -> None:
        """Check the master, refuse when a live manager already drives the vehicle (dead ones are cleaned up)."""
        require_rospy()
        uri = require_master()
        import rospy

        spec = self.file
        for note in claim_vehicle(spec.start.topic, uri):
            self.tracker.note(note)
        self._start_cls = self._cls(spec.start.type)
        status_cls = self._cls(spec.status.type)
        self._init_node()
        self._publisher = rospy.Publisher(spec.start.topic, self._start_cls, queue_size=10, latch=False)
        rospy.Subscriber(spec.status.topic, status_cls, self._on_status, queue_size=100)
        if spec.heartbeat is not None:
            rospy.Subscriber(spec.heartbeat.topic, self._cls(spec.heartbeat.type), self._on_heartbeat, queue_size=10)
        if spec.objects is not None:
            rospy.Subscriber(spec.objects.topic, self._cls(spec.objects.type), self._on_objects, queue_size=100)

    # ------------------------------------------------------------------ callbacks (rospy threads)

    def _matching(self, mission_id: int | None, tag: str | None) -> MissionRecord | None:
        current = self.tracker.current
        if current is None:
            return None
        if mission_id is not None:
            return current if current.start.mission_id == mission_id else None
        return current if tag == self._sent_name else None

    def _on_status(self, msg: Any) -> None:
        reading = read_status(self.file.status, msg)
        tracker = self.tracker
        with tracker.lock:
            if isinstance(reading, str):
                tracker.note(f"{reading}; ignored")
                return
            record = self._matching(reading.mission_id, reading.tag)
            if record is None:
                if reading.mission_id is not None and reading.mission_id not in self._known_ids:
                    tag = reading.tag if reading.tag is not None else "?"
                    tracker.note(
                        f"ignored a status for unknown mission id {reading.mission_id} ({tag!r}, {reading.word})"
                    )
                elif reading.mission_id is None and reading.tag not in self._names:
                    tracker.note(f"ignored a status for {reading.tag!r} ({reading.word}): no mission of the link's")
                return
            if reading.state is None:
                tracker.note(f"mission {record.start.tag!r}: status {reading.word!r} is none the link file declares")
            elif reading.state == "RUNNING":
                tracker.mark(record, None)
            else:
                tracker.mark(record, reading.state, "" if reading.state == "SUCCESS" else reading.reason)

    def _on_objects(self, msg: Any) -> None:
        spec = self.file.objects
        assert spec is not None
        values = {memory: list(getattr(msg, attr)) for memory, attr in spec.memory.items()}
        with self.tracker.lock:
            if self.tracker.current is not None:
                self.tracker.current.objects = values

    # ------------------------------------------------------------------ missions

    def _message(self, fields: Mapping[str, Any], mission_id: int) -> Any:
        import rospy

        msg = self._start_cls()
        start = self.file.start
        values = dict(fields)
        if start.id_field is not None:
            values[start.id_field] = mission_id
        for name, value in values.items():
            if name not in self._start_cls.__slots__:
                known = ", ".join(s for s in self._start_cls.__slots__ if s != "header")
                raise LinkSpecError(f"{self.link_spec.path}: {start.type} has no field {name!r} (fields: {known})")
            setattr(msg, name, value)
        if "header" in self._start_cls.__slots__:
            msg.header.stamp = rospy.Time.now()
        return msg

    def _wait_for_vehicle(self) -> bool:
        deadline = time.monotonic() + self.file.timeouts.start_s
        while self._publisher.get_num_connections() == 0:
            if time.monotonic() > deadline:
                return False
            time.sleep(POLL_S)
        return True

    def _fresh_id(self) -> int:
        self._next_id += 1
        self._known_ids.add(self._next_id)
        return self._next_id

    def start(self, tag: str, fields: Mapping[str, Any]) -> MissionStart:
        """Publish the start message of ``tag`` with a fresh mission id."""
        mission_id = self._fresh_id()
        subscribed = self._wait_for_vehicle()
        msg = self._message(fields, mission_id)
        start = MissionStart(mission_id, tag, time.monotonic())
        echoed = self.file.status.echoes_field
        self._sent_name = str(fields.get(echoed, tag)) if echoed else tag
        record = self.tracker.begin(start)
        if not subscribed:
            with self.tracker.lock:  # never sent: known not to run
                self.tracker.mark(record, "FAILURE", self._nobody_listens())
            return start
        self._no_subscriber_since = None
        self._publish(msg, tag)
        return start

    def _nobody_listens(self) -> str:
        """Why no start could be sent: nobody subscribes, or subscribers refused our type."""
        topic, type_name = self.file.start.topic, self.file.start.type
        others = [n for n in subscribers_of(topic) if not n.startswith(f"/{self.node_name}_")]
        if others:
            return (
                f"{', '.join(others)} subscribe(s) to {topic} but took no connection from this manager: they expect "
                f"another message type than {type_name} (md5 {self._start_cls._md5sum}); check start.type"
            )
        return f"no vehicle subscribes to {topic}"

    def _publish(self, msg: Any, tag: str) -> None:
        from rospy.exceptions import ROSSerializationException

        try:
            self._publisher.publish(msg)
        except ROSSerializationException as exc:
            raise LinkSpecError(
                f"{self.link_spec.path}: the message for {tag!r} does not fit {self.file.start.type}: {exc}; "
                "`mmf validate` checks the table's values against the message"
            ) from None

    def _send(self, fields: Mapping[str, Any], tag: str, mission_id: int) -> bool:
        tag_field = self.file.start.tag_field
        values = dict(fields)
        if tag_field is not None:
            values[tag_field] = tag
        if self._publisher.get_num_connections() == 0:
            return False
        self._publish(self._message(values, mission_id), tag)
        return True

    def stop(self, reason: str) -> None:
        """Publish the stop message (it aborts whatever mission runs)."""
        if self._wait_for_vehicle():
            self._send(self.file.start.stop_fields, "stop", self._fresh_id())

    def _give_up(self, start: MissionStart) -> str:
        spec = self.file.start
        if spec.give_up == "cancel" and spec.cancel_fields:
            sent = self._send(spec.cancel_fields, start.tag, start.mission_id)
            return f"cancel of id {start.mission_id} sent" if sent else "no vehicle subscribes to take the cancel"
        sent = self._send(spec.stop_fields, "stop", self._fresh_id())
        return "stop message sent" if sent else "no vehicle subscribes to take the stop message"

    def _lost(self, sent: float) -> str | None:
        now = time.monotonic()
        limit = self.file.timeouts.link_lost_s
        if self.file.heartbeat is not None:
            if now - max(self._last_heartbeat or sent, sent) > limit:
                return f"Link to the vehicle lost: nothing on {self.file.heartbeat.topic} for {limit:.1f} s"
            return None
        # No heartbeat declared: the vehicle's subscription to the start topic is the sign of life.
        if self._publisher.get_num_connections() > 0:
            self._no_subscriber_since = None
            return None
        self._no_subscriber_since = self._no_subscriber_since or now
        if now - self._no_subscriber_since > limit:
            return f"Link to the vehicle lost: nothing subscribes to {self.file.start.topic} for {limit:.1f} s"
        return None

    def wait(self, start: MissionStart, should_stop: Callable[[], bool]) -> MissionOutcome:
        """Poll until the final status (and the log lines behind it), a lost link or a start given up."""
        return self.tracker.wait(
            start, should_stop, stop=self.stop, give_up=lambda: self._give_up(start), lost=self._lost
        )
