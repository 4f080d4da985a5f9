"""The vehicle side of the ROS 1 link: a world and its behavior trees served as a ROS node.

A start message on the link's start topic queues a mission; the main thread runs it on the executor (the
world ticks its simulator there), while rospy's threads deliver stop messages and timers publish the
heartbeat (odometry) and the RViz markers. What the world logs goes to ``/rosout`` under its own node
names, its statuses and objects to the link's topics.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from mmframework.errors import MmfError
from mmframework.link.errors import LinkError
from mmframework.link.live import LiveObject, LiveWorld, Shape
from mmframework.link.spec import TopicLinkFile

from .env import require_master, require_rospy
from .messages import message_class

if TYPE_CHECKING:
    from mmframework.bt.executor import Executor
    from mmframework.link.spec import LinkSpec
    from mmframework.world import World

FRAME = "world_ned"
"""The vehicle's local frame: x north, y east, z down (the markers' and the odometry's)."""
MAP_FRAME = "map"
"""ROS's usual east-north-up world frame (REP 105); a static transform places ``FRAME`` in it."""
BASE_FRAME = "base_link"
"""The vehicle's body, moved in ``FRAME`` by the odometry (a transform on /tf with each sample)."""
NED_IN_ENU = (0.7071067811865476, 0.7071067811865476, 0.0, 0.0)
"""x, y, z, w: half a turn about the north-east diagonal takes east-north-up axes to north-east-down ones."""
MARKERS_TOPIC = "/mmf/markers"
HEARTBEAT_PERIOD_S = 0.1
MARKERS_PERIOD_S = 1.0
_LEVELS = {"DEBUG": 1, "INFO": 2, "WARN": 4, "ERROR": 8, "FATAL": 16}


class RosSink:
    """The ``VehicleSink`` that publishes on the link's topics (stamped with ROS wall time)."""

    def __init__(self, link_spec: LinkSpec) -> None:
        """Advertise the status, objects, log and heartbeat topics."""
        import rospy
        from rosgraph_msgs.msg import Log

        spec = link_spec.file
        assert isinstance(spec, TopicLinkFile) and spec.heartbeat is not None
        dirs = link_spec.message_dirs
        self.spec = spec
        self._words: dict[str, str] = {}  # each state to the first word the link file gives it
        for word, state in spec.status.states.items():
            self._words.setdefault(state, word)
        self._status_cls = message_class(spec.status.type, dirs)
        self._heartbeat_cls = message_class(spec.heartbeat.type, dirs)
        self._objects_cls = message_class(spec.objects.type, dirs) if spec.objects is not None else None
        self._log_cls = Log
        self.status_pub = rospy.Publisher(spec.status.topic, self._status_cls, queue_size=100)
        self.log_pub = rospy.Publisher(spec.log.topic, Log, queue_size=1000)
        self.heartbeat_pub = rospy.Publisher(spec.heartbeat.topic, self._heartbeat_cls, queue_size=10)
        self.objects_pub = (
            rospy.Publisher(spec.objects.topic, self._objects_cls, queue_size=100) if spec.objects is not None else None
        )
        self.finals: set[int] = set()
        self._lock = threading.Lock()
        self.frames = Frames.advertise()

    @staticmethod
    def _now() -> Any:
        import rospy

        return rospy.Time.now()

    def log(self, time: float, level: str, node: str, text: str) -> None:
        """Publish a ``rosgraph_msgs/Log`` under the world's node name."""
        msg = self._log_cls(level=_LEVELS.get(level.upper(), 2), name=node, msg=text)
        msg.header.stamp = self._now()
        with self._lock:
            self.log_pub.publish(msg)

    def odometry(self, time: float, north: float, east: float, yaw: float, speed: float, yaw_rate: float) -> None:
        """Publish the heartbeat: ``nav_msgs/Odometry`` in the NED frame (x north, y east), and its transform."""
        import math

        msg = self._heartbeat_cls()
        if hasattr(msg, "pose"):
            msg.header.stamp = self._now()
            msg.header.frame_id = FRAME
            msg.child_frame_id = BASE_FRAME
            msg.pose.pose.position.x, msg.pose.pose.position.y = north, east
            msg.pose.pose.orientation.z, msg.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            msg.twist.twist.linear.x, msg.twist.twist.angular.z = speed, yaw_rate
            if self.frames is not None:
                self.frames.moved(msg.header.stamp, msg.pose.pose)
        self.heartbeat_pub.publish(msg)

    def mission_status(
        self, time: float, tag: str, mission_id: int, status: str, reason: str, buoys_found: list[str]
    ) -> None:
        """Publish a status on the link's status topic."""
        spec = self.spec.status
        msg = self._status_cls()
        if spec.id_field:
            setattr(msg, spec.id_field, mission_id)
        assert spec.state_field is not None  # VehicleServer serves field statuses only
        setattr(msg, spec.state_field, self._words.get(status, status))
        if spec.tag_field:
            setattr(msg, spec.tag_field, tag)
        if spec.reason_field:
            setattr(msg, spec.reason_field, reason)
        if hasattr(msg, "buoys_found"):
            msg.buoys_found = list(buoys_found)
        if hasattr(msg, "header"):
            msg.header.stamp = self._now()
        if status != "RUNNING":
            self.finals.add(mission_id)
        with self._lock:  # after the log lines published before it
            self.status_pub.publish(msg)

    def objects(self, time: float, tag: str, mission_id: int, objects: Sequence[LiveObject]) -> None:
        """Publish the mission objects (``mmf_msgs/MissionObjects`` fields)."""
        if self.objects_pub is None or self._objects_cls is None:
            return
        msg = self._objects_cls()
        msg.header.stamp = self._now()
        msg.mission_tag, msg.mission_id = tag, mission_id
        msg.ids = [o.id for o in objects]
        msg.kinds = [o.kind for o in objects]
        msg.north = [o.north for o in objects]
        msg.east = [o.east for o in objects]
        msg.colors = list(dict.fromkeys(o.kind for o in objects))
        self.objects_pub.publish(msg)


class Frames:
    """The vehicle's frames on tf: ``FRAME`` in ``MAP_FRAME`` (static, latched) and ``BASE_FRAME`` in ``FRAME``.

    Without them RViz has no transform for the markers' frame and its Global Status warns.
    """

    def __init__(self, static: Any, moving: Any, tf_message: Any, transform: Any) -> None:
        self._moving = moving
        self._tf_message = tf_message
        self._transform = transform
        placed = self._stamped(MAP_FRAME, FRAME)
        placed.transform.rotation.x, placed.transform.rotation.y, placed.transform.rotation.z = NED_IN_ENU[:3]
        placed.transform.rotation.w = NED_IN_ENU[3]
        static.publish(tf_message([placed]))

    @classmethod
    def advertise(cls) -> Frames | None:
        """Publish the static transform; None where tf2_msgs is not installed (`make setup-ros` installs it)."""
        import rospy

        try:
            from geometry_msgs.msg import TransformStamped
            from tf2_msgs.msg import TFMessage
        except ImportError:
            rospy.logwarn("tf2_msgs is not installed: no transforms, so RViz warns about the fixed frame")
            return None
        static = rospy.Publisher("/tf_static", TFMessage, queue_size=1, latch=True)
        moving = rospy.Publisher("/tf", TFMessage, queue_size=10)
        return cls(static, moving, TFMessage, TransformStamped)

    def _stamped(self, parent: str, child: str) -> Any:
        import rospy

        transform = self._transform()
        transform.header.stamp = rospy.Time.now()
        transform.header.frame_id, transform.child_frame_id = parent, child
        return transform

    def moved(self, stamp: Any, pose: Any) -> None:
        """The body at ``pose`` in ``FRAME``."""
        transform = self._stamped(FRAME, BASE_FRAME)
        transform.header.stamp = stamp
        transform.transform.translation.x, transform.transform.translation.y = pose.position.x, pose.position.y
        transform.transform.rotation = pose.orientation
        self._moving.publish(self._tf_message([transform]))


def marker_array(shapes: list[Shape]) -> Any:
    """RViz markers of the world's shapes (frame ``world_ned``: x north, y east)."""
    import rospy
    from geometry_msgs.msg import Point
    from std_msgs.msg import ColorRGBA
    from visualization_msgs.msg import Marker, MarkerArray

    kinds = {"line": Marker.LINE_STRIP, "points": Marker.SPHERE_LIST, "circle": Marker.CYLINDER}
    array = MarkerArray()
    now = rospy.Time.now()
    for k, shape in enumerate(shapes):
        marker = Marker()
        marker.header.frame_id, marker.header.stamp = FRAME, now
        marker.ns, marker.id, marker.type, marker.action = shape.name.split("/")[0], k, kinds[shape.kind], Marker.ADD
        marker.color = ColorRGBA(*shape.color)
        marker.pose.orientation.w = 1.0
        if shape.kind == "circle":
            marker.pose.position.x, marker.pose.position.y = shape.points[0]
            marker.scale.x = marker.scale.y = 2 * shape.radius
            marker.scale.z = 0.05
        else:
            marker.points = [Point(n, e, 0.0) for n, e in shape.points]
            marker.scale.x = marker.scale.y = marker.scale.z = shape.radius
        array.markers.append(marker)
    return array


class VehicleServer:
    """A live world and its executor behind the link's topics.

    Starts queue and run one at a time on the main thread. The vehicle side keeps the at-most-once promise the
    link file makes: a cancel for an id drops that start if it waits (or was never seen: the id is refused
    for good) and answers with an ABORTED status for it, or aborts it if it runs; a stop aborts the running
    mission and drops every waiting start; a start older than ``start.deadline_s`` (by its header stamp) when
    its turn comes is refused with a FAILURE status.

    Args:
        link_spec: the vehicle's link file (``transport: ros1``, statuses with fields, a heartbeat).
        world: the world (a ``LiveWorld``).
        executor: runs the missions' trees on ``world``.
        speed: simulated seconds per wall second (1: real time; 0: as fast as possible).
        node_name: the ROS node name.
    """

    def __init__(
        self,
        link_spec: LinkSpec,
        world: World,
        executor: Executor,
        *,
        speed: float = 1.0,
        node_name: str = "mmf_vehicle",
    ) -> None:
        if not isinstance(world, LiveWorld):
            msg = f"this vehicle's world ({type(world).__name__}) cannot be served live (it is no LiveWorld)"
            raise LinkError(msg)
        file = link_spec.file
        if not isinstance(file, TopicLinkFile):
            raise LinkError(f"{link_spec.path}: mmf vehicle serves topic links (transport: ros1), not {file.transport}")
        if file.status.state_field is None or file.heartbeat is None:
            msg = (
                f"{link_spec.path}: mmf vehicle publishes statuses by field and a heartbeat: give status.state_field "
                "and heartbeat (a link that reads statuses with a pattern is for a vehicle that has its own side)"
            )
            raise LinkError(msg)
        self.link_spec = link_spec
        self.file: TopicLinkFile = file
        self.world: LiveWorld = world
        self.executor = executor
        self.speed = speed
        self.node_name = node_name
        self._queue: queue.Queue[Any] = queue.Queue()
        self._stop = threading.Event()
        self._sink: RosSink | None = None
        self._aborted = False
        self._lock = threading.Lock()
        self._waiting: dict[int, str] = {}  # id -> tag of queued starts
        self._dropped: set[int] = set()  # ids cancelled or stopped before they began: never run
        self._ended: set[int] = set()  # ids that ran or were refused: a late cancel changes nothing
        self._running: int | None = None

    def serve(self, *, ready: Any = None) -> None:
        """Run until the node is shut down (SIGINT/SIGTERM)."""
        require_rospy()
        require_master()
        import rospy

        spec = self.file
        start_cls = message_class(spec.start.type, self.link_spec.message_dirs)
        rospy.init_node(self.node_name)
        sink = self._sink = RosSink(self.link_spec)
        from visualization_msgs.msg import MarkerArray

        markers = rospy.Publisher(MARKERS_TOPIC, MarkerArray, queue_size=1, latch=True)
        self.world.attach(sink)
        self.world.set_pace(self.speed)
        rospy.Subscriber(spec.start.topic, start_cls, self._on_start, queue_size=100)
        rospy.Timer(rospy.Duration(HEARTBEAT_PERIOD_S), lambda _e: self.world.publish_state())
        rospy.Timer(rospy.Duration(MARKERS_PERIOD_S), lambda _e: markers.publish(marker_array(self.world.shapes())))
        if ready is not None:
            ready()
        while not rospy.is_shutdown():
            try:
                msg = self._queue.get(timeout=0.05)
            except queue.Empty:
                self._handle_stop()
                continue
            self._run(msg)

    # ------------------------------------------------------------------ messages (rospy's thread)

    def _matches(self, msg: Any, fields: dict[str, Any] | None) -> bool:
        return bool(fields) and all(getattr(msg, k, None) == v for k, v in (fields or {}).items())

    def _id_of(self, msg: Any) -> int | None:
        id_field = self.file.start.id_field
        return int(getattr(msg, id_field)) if id_field else None

    def _tag_of(self, msg: Any) -> str:
        tag_field = self.file.start.tag_field
        return str(getattr(msg, tag_field)) if tag_field else ""

    def _answer(self, tag: str, mission_id: int, state: str, reason: str) -> None:
        sink = self._sink
        assert sink is not None
        sink.log(0.0, "WARN" if state == "ABORTED" else "ERROR", f"/{self.node_name}", f"Mission '{tag}' {reason}.")
        sink.mission_status(0.0, tag, mission_id, state, reason, [])

    def _on_start(self, msg: Any) -> None:
        start = self.file.start
        mission_id = self._id_of(msg)
        if self._matches(msg, start.stop_fields):
            self._stop.set()  # the main thread stops the world: the simulator is not thread-safe
            with self._lock:
                waiting, self._waiting = self._waiting, {}
                self._dropped.update(waiting)
            for dropped_id, tag in waiting.items():
                self._answer(tag, dropped_id, "ABORTED", "dropped: a stop arrived before it began")
        elif mission_id is not None and self._matches(msg, start.cancel_fields):
            self._cancel(mission_id, self._tag_of(msg))
        else:
            with self._lock:
                if mission_id is not None:
                    if mission_id in self._dropped:
                        return  # cancelled before it arrived: answered then
                    self._waiting[mission_id] = self._tag_of(msg)
            self._queue.put(msg)

    def _cancel(self, mission_id: int, tag: str) -> None:
        with self._lock:
            if mission_id == self._running:
                self._stop.set()  # the running mission aborts and reports ABORTED itself
                return
            if mission_id in self._dropped or mission_id in self._ended:
                return  # answered already
            tag = self._waiting.pop(mission_id, tag)
            self._dropped.add(mission_id)
        self._answer(tag, mission_id, "ABORTED", "cancelled before it began: it will not run")

    def _handle_stop(self) -> bool:
        """A stop received while idle: the world stops its guidance (the main thread owns the simulator)."""
        if self._stop.is_set():
            self._stop.clear()
            self.world.stop("stop message received")
        return False

    def _mission_should_stop(self) -> bool:
        # Only a stop received during this mission ends it: the world's flag may still be set by the last abort.
        # A node shut down (Ctrl-C, SIGTERM) ends the running mission too, rather than finishing it unseen.
        import rospy

        if not self._aborted and (self._stop.is_set() or rospy.is_shutdown()):
            self._stop.clear()
            self._aborted = True
            if not rospy.is_shutdown():
                self.world.stop("stop message received")
        return self._aborted

    # ------------------------------------------------------------------ running (the main thread)

    def _too_old(self, msg: Any) -> str | None:
        import rospy

        deadline = self.file.start.deadline_s
        header = getattr(msg, "header", None)
        if deadline is None or header is None:
            return None
        age = (rospy.Time.now() - header.stamp).to_sec()
        if age > deadline:
            return f"refused: sent {age:.1f} s ago, older than the deadline of {deadline:.1f} s"
        return None

    def _run(self, msg: Any) -> None:
        import rospy

        start = self.file.start
        fields = {name: getattr(msg, name) for name in msg.__slots__ if name not in ("header", start.tag_field)}
        tag = self._tag_of(msg)
        mission_id = self._id_of(msg)
        key = mission_id if mission_id is not None else 0
        sink = self._sink
        assert sink is not None
        with self._lock:
            if mission_id is not None:
                self._waiting.pop(mission_id, None)
                if mission_id in self._dropped:
                    return  # cancelled or stopped while it waited: answered then
            self._running = mission_id
            self._stop.clear()
        self._aborted = False
        try:
            if (too_old := self._too_old(msg)) is not None:
                self._answer(tag, key, "FAILURE", too_old)
                return
            self.world.accept_start(tag, fields)
            result = self.executor.run_task(tag, should_stop=self._mission_should_stop)
        except MmfError as exc:
            sink.log(0.0, "ERROR", f"/{self.node_name}", f"Mission '{tag}' refused: {exc}")
            sink.mission_status(0.0, tag, key, "FAILURE", str(exc), [])
            return
        finally:
            with self._lock:
                self._running = None
                if mission_id is not None:
                    self._ended.add(mission_id)
        # A tree that ended without reporting its final status (or one that never began).
        if key not in sink.finals and not rospy.is_shutdown():
            sink.mission_status(0.0, tag, key, result.status, result.reason, [])
