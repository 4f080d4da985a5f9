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
        dirs = (link_spec.messages_dir,) if link_spec.messages_dir is not None else ()
        self.spec = spec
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
        setattr(msg, spec.id_field, mission_id)
        setattr(msg, spec.state_field, status)
        if spec.tag_field:
            setattr(msg, spec.tag_field, tag)
        if spec.reason_field:
            setattr(msg, spec.reason_field, reason)
        if hasattr(msg, "buoys_found"):
            msg.buoys_found = list(buoys_found)
        if hasattr(msg, "header"):
            msg.header.stamp = self._now()
        if status not in spec.running:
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

    Args:
        link_spec: the vehicle's link file.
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
        self.link_spec = link_spec
        self.world: LiveWorld = world
        self.executor = executor
        self.speed = speed
        self.node_name = node_name
        self._queue: queue.Queue[Any] = queue.Queue()
        self._stop = threading.Event()
        self._sink: RosSink | None = None
        self._aborted = False

    def serve(self, *, ready: Any = None) -> None:
        """Run until the node is shut down (SIGINT/SIGTERM)."""
        require_rospy()
        require_master()
        import rospy

        spec = self.link_spec.file
        dirs = (self.link_spec.messages_dir,) if self.link_spec.messages_dir is not None else ()
        start_cls = message_class(spec.start.type, dirs)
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

    # ------------------------------------------------------------------ messages

    def _is_stop(self, msg: Any) -> bool:
        return all(getattr(msg, k, None) == v for k, v in self.link_spec.file.start.stop_fields.items())

    def _on_start(self, msg: Any) -> None:
        if self._is_stop(msg):
            self._stop.set()  # the main thread stops the world: the simulator is not thread-safe
        else:
            self._queue.put(msg)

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

    def _run(self, msg: Any) -> None:
        import rospy

        start = self.link_spec.file.start
        fields = {name: getattr(msg, name) for name in msg.__slots__ if name not in ("header", start.tag_field)}
        tag = str(getattr(msg, start.tag_field)) if start.tag_field else ""
        mission_id = int(fields[start.id_field])
        sink = self._sink
        assert sink is not None
        self._stop.clear()
        self._aborted = False
        try:
            self.world.accept_start(tag, fields)
            result = self.executor.run_task(tag, should_stop=self._mission_should_stop)
        except MmfError as exc:
            sink.log(0.0, "ERROR", f"/{self.node_name}", f"Mission '{tag}' refused: {exc}")
            sink.mission_status(0.0, tag, mission_id, "FAILURE", str(exc), [])
            return
        # A tree that ended without reporting its final status (or one that never began).
        if mission_id not in sink.finals and not rospy.is_shutdown():
            sink.mission_status(0.0, tag, mission_id, result.status, result.reason, [])
