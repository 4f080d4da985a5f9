"""The manager's side of a ROS 1 actionlib link: one goal per mission; stop and give-up are actionlib cancels.

actionlib numbers goals itself (``goal_id``: this node, a counter and the send time) and reports each goal's
status: PENDING until the server accepts it, ACTIVE while it runs, then SUCCEEDED, ABORTED, REJECTED,
PREEMPTED or RECALLED. A cancel of a goal the server has not begun recalls it (and an ActionServer keeps a
cancel for a goal it has not seen yet, so the goal is recalled on arrival): that is the at-most-once start,
done the standard way. The tracker (``mmframework.link.tracker``) decides the outcome as for topic links.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from typing import Any

from mmframework.link.errors import LinkSpecError
from mmframework.link.protocol import FinalState, MissionOutcome, MissionStart
from mmframework.link.spec import ActionLinkFile, LinkSpec
from mmframework.link.tracker import MissionRecord
from mmframework.logs.mission_events import MissionEvent

from .env import require_master, require_rospy
from .graph import claim_vehicle
from .link_base import Ros1LinkBase

STATUS_TYPE = "actionlib_msgs/GoalStatusArray"

# GoalStatus numbers (actionlib_msgs/GoalStatus), so the table needs no import at module load.
PENDING, ACTIVE, PREEMPTED, SUCCEEDED, ABORTED, REJECTED, PREEMPTING, RECALLING, RECALLED, LOST = range(10)
GOAL_STATES: dict[int, FinalState] = {
    SUCCEEDED: "SUCCESS",
    ABORTED: "FAILURE",
    REJECTED: "FAILURE",
    PREEMPTED: "ABORTED",
    RECALLED: "ABORTED",
}
"""What a terminal goal status means for the task (a result state_field, if declared, may say otherwise)."""
STATUS_NAMES = {
    PENDING: "PENDING",
    ACTIVE: "ACTIVE",
    PREEMPTED: "PREEMPTED",
    SUCCEEDED: "SUCCEEDED",
    ABORTED: "ABORTED",
    REJECTED: "REJECTED",
    PREEMPTING: "PREEMPTING",
    RECALLING: "RECALLING",
    RECALLED: "RECALLED",
    LOST: "LOST",
}


class Ros1ActionLink(Ros1LinkBase):
    """A ``MissionLink`` to an actionlib action server (``transport: ros1_action``) through ``ROS_MASTER_URI``.

    Args:
        link_spec: the vehicle's link file.
        node_name: base name of this manager's node (made unique per process).
    """

    def __init__(self, link_spec: LinkSpec, node_name: str = "mmf_manager") -> None:
        if not isinstance(link_spec.file, ActionLinkFile):
            raise LinkSpecError(f"{link_spec.path}: an action link needs transport: ros1_action")
        super().__init__(link_spec, node_name)
        self.file: ActionLinkFile = link_spec.file
        self._client: Any = None
        self._goal_cls: Any = None
        self._handle: Any = None
        self._goal_id = ""  # actionlib's id of the goal in flight
        self._count = 0

    def open(self) -> None:
        """Check the master, refuse when a live manager already sends goals (dead ones are cleaned up)."""
        require_rospy()
        uri = require_master()
        import actionlib
        import rospy

        spec = self.file
        for note in claim_vehicle(f"{spec.action.name}/goal", uri):
            self.tracker.note(note)
        action_cls = self._cls(f"{spec.action.type}Action")
        self._goal_cls = self._cls(f"{spec.action.type}Goal")
        self._init_node()
        self._client = actionlib.ActionClient(spec.action.name, action_cls)
        beat_topic, beat_type = (
            (spec.heartbeat.topic, spec.heartbeat.type)
            if spec.heartbeat is not None
            else (f"{spec.action.name}/status", STATUS_TYPE)
        )
        rospy.Subscriber(beat_topic, self._cls(beat_type), self._on_heartbeat, queue_size=10)
        # Results of our goals also directly: actionlib's client marks a goal LOST (and drops its result) when
        # the server's status lists it late, e.g. a goal that reaches the server after it was cancelled.
        rospy.Subscriber(
            f"{spec.action.name}/result", self._cls(f"{spec.action.type}ActionResult"), self._on_result, queue_size=10
        )

    @property
    def _beat_topic(self) -> str:
        return self.file.heartbeat.topic if self.file.heartbeat is not None else f"{self.file.action.name}/status"

    # ------------------------------------------------------------------ callbacks (rospy threads)

    def _final(self, status: int, text: str, result: Any) -> tuple[FinalState, str] | None:
        """The task state and reason of a goal that reached ``status`` (None: not terminal, or lost)."""
        state = GOAL_STATES.get(status)
        if state is None:
            return None
        spec = self.file.result
        reason = text
        if result is not None and spec.reason_field:
            reason = str(getattr(result, spec.reason_field)) or reason
        if result is not None and spec.state_field and status in (SUCCEEDED, ABORTED):
            word = str(getattr(result, spec.state_field))
            declared = spec.states.get(word)
            if declared is None:
                self.tracker.note(f"result state {word!r} is none the link file declares; the goal status counts")
            elif declared != "RUNNING":
                state = declared
        return state, "" if state == "SUCCESS" else reason or STATUS_NAMES[status]

    def _on_transition(self, record: MissionRecord, handle: Any) -> None:
        import actionlib

        comm = handle.get_comm_state()
        status = int(handle.get_goal_status())
        tracker = self.tracker
        with tracker.lock:
            if tracker.current is not record:
                return
            if status in (ACTIVE, PREEMPTING):
                tracker.mark(record, None)
            if comm == actionlib.CommState.LOST:
                tracker.note(f"actionlib lost track of the goal of {record.start.tag!r} (the server did not list it)")
            elif comm == actionlib.CommState.DONE:
                self._ended(record, status, str(handle.get_goal_status_text() or ""), handle.get_result())

    def _ended(self, record: MissionRecord, status: int, text: str, result: Any) -> None:
        """A terminal status of the goal in flight (under the tracker's lock)."""
        final = self._final(status, text, result)
        if final is None or record.final is not None:
            return
        if result is not None:
            for memory, attr in self.file.result.memory.items():
                record.objects[memory] = list(getattr(result, attr))
        self.tracker.mark(record, *final)

    def _on_result(self, msg: Any) -> None:
        with self.tracker.lock:
            record = self.tracker.current
            if record is not None and self._goal_id and msg.status.goal_id.id == self._goal_id:
                self._ended(record, int(msg.status.status), str(msg.status.text), msg.result)

    def _on_feedback(self, record: MissionRecord, _handle: Any, feedback: Any) -> None:
        spec = self.file.feedback
        with self.tracker.lock:
            if self.tracker.current is not record:
                return
            if spec.text_field and (text := str(getattr(feedback, spec.text_field))):
                event = MissionEvent(time.time_ns(), spec.level, self.file.action.name, text, "/rosout")
                self.tracker.add_event(record, event)
            for memory, attr in spec.memory.items():
                record.objects[memory] = list(getattr(feedback, attr))

    # ------------------------------------------------------------------ missions

    def _goal(self, fields: Mapping[str, Any]) -> Any:
        goal = self._goal_cls()
        for name, value in fields.items():
            if name not in self._goal_cls.__slots__:
                known = ", ".join(self._goal_cls.__slots__)
                raise LinkSpecError(
                    f"{self.link_spec.path}: {self.file.action.type}Goal has no field {name!r} (fields: {known})"
                )
            setattr(goal, name, value)
        return goal

    def start(self, tag: str, fields: Mapping[str, Any]) -> MissionStart:
        """Send the goal of ``tag``; actionlib gives it its goal id."""
        import rospy

        self._count += 1
        goal = self._goal(fields)
        timeout = self.file.timeouts.start_s
        found = self._client.wait_for_server(rospy.Duration.from_sec(timeout))
        start = MissionStart(self._count, tag, time.monotonic())
        record = self.tracker.begin(start)
        if not found:
            with self.tracker.lock:  # never sent: known not to run
                self.tracker.mark(
                    record, "FAILURE", f"no action server at {self.file.action.name} within {timeout:.1f} s"
                )
            return start
        # Not under the tracker's lock: actionlib calls transition_cb holding its own lock (lock order).
        self._handle = self._client.send_goal(
            goal,
            transition_cb=lambda handle: self._on_transition(record, handle),
            feedback_cb=lambda handle, feedback: self._on_feedback(record, handle, feedback),
        )
        self._goal_id = str(self._handle.comm_state_machine.action_goal.goal_id.id)
        return start

    def stop(self, reason: str) -> None:
        """Cancel the goal in flight, or every goal on the server when none is (a stop tag between missions)."""
        with self.tracker.lock:
            in_flight = self.tracker.current is not None and self._handle is not None
        if in_flight:
            self._handle.cancel()
        elif self._client is not None:
            self._client.cancel_all_goals()

    def _give_up(self) -> str:
        if self._handle is None:
            return "no goal was sent"
        self._handle.cancel()
        return "actionlib cancel sent"

    def _lost(self, sent: float) -> str | None:
        limit = self.file.timeouts.link_lost_s
        if time.monotonic() - max(self._last_heartbeat or sent, sent) > limit:
            return f"Link to the vehicle lost: nothing on {self._beat_topic} for {limit:.1f} s"
        return None

    def wait(self, start: MissionStart, should_stop: Callable[[], bool]) -> MissionOutcome:
        """Poll until the goal ends (and the log lines behind it), the link is lost or the goal is given up."""
        try:
            return self.tracker.wait(start, should_stop, stop=self.stop, give_up=self._give_up, lost=self._lost)
        finally:
            with self.tracker.lock:
                if self.tracker.current is None:
                    self._handle = None
