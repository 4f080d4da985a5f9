"""What the operator sees of a live ROS 1 vehicle: its heartbeat and odometry, mission objects and RViz markers.

``VehicleWatch`` subscribes, on the node the manager's link opened (``Ros1MissionLink.open``), to the topics the
vehicle side publishes besides the mission interface, and hands them on in neutral form (``link.live``: x north,
y east, metres): the web console draws its map from them (``web.live``). A frame whose name ends in ``ned`` is
north-east-down, as Zeno's ``world_ned``; any other is ROS's usual east-north-up. Callbacks run on rospy's threads.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, Protocol

from mmframework.link.live import LiveObject, Shape
from mmframework.link.spec import TopicLinkFile

from .messages import message_class
from .vehicle_side import MARKERS_TOPIC

if TYPE_CHECKING:
    from mmframework.link.spec import LinkSpec

# visualization_msgs/Marker types and actions
_LINE_STRIP, _CYLINDER = 4, 3
_LISTS = {5, 6, 7, 8}  # line list, cube list, sphere list, points
_DELETE, _DELETE_ALL = 2, 3


class WatchTarget(Protocol):
    """Where the watch hands what it hears (``web.live.LiveFeed``)."""

    def heartbeat(self) -> None:
        """The heartbeat topic spoke."""

    def odometry(self, stamp: float, north: float, east: float, yaw: float) -> None:
        """The vehicle's pose: yaw in radians, clockwise from north; ``stamp`` the message's, in seconds."""

    def objects(self, objects: Sequence[LiveObject]) -> None:
        """The mission objects the vehicle reported last."""

    def shapes(self, shapes: Sequence[Shape]) -> None:
        """The vehicle's whole map, as its markers stand now."""


def is_ned(frame_id: str) -> bool:
    """Whether a frame is north-east-down (its name ends in ``ned``)."""
    return frame_id.lower().rstrip("/").endswith("ned")


def north_east(x: float, y: float, ned: bool) -> tuple[float, float]:
    """A point of a frame as (north, east)."""
    return (x, y) if ned else (y, x)


def yaw_of(orientation: Any, ned: bool) -> float:
    """The heading of a quaternion: radians, clockwise from north."""
    x, y, z, w = orientation.x, orientation.y, orientation.z, orientation.w
    turn = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))  # about the frame's z axis
    return turn if ned else math.pi / 2 - turn


def marker_shape(marker: Any) -> Shape:
    """A ``visualization_msgs/Marker`` as a neutral shape (the inverse of ``vehicle_side.marker_array``)."""
    ned = is_ned(marker.header.frame_id)
    origin = marker.pose.position
    colour = (marker.color.r, marker.color.g, marker.color.b, marker.color.a)
    name = marker.ns or "marker"
    if marker.type == _LINE_STRIP or marker.type in _LISTS:
        points = tuple(north_east(origin.x + p.x, origin.y + p.y, ned) for p in marker.points)
        if marker.type == _LINE_STRIP:
            return Shape(name, "line", points, colour, float(marker.scale.x))
        return Shape(name, "points", points, colour, float(marker.scale.x))
    centre = (north_east(origin.x, origin.y, ned),)
    if marker.type == _CYLINDER:
        return Shape(name, "circle", centre, colour, float(marker.scale.x) / 2)
    return Shape(name, "points", centre, colour, float(marker.scale.x))


def live_objects(msg: Any) -> list[LiveObject]:
    """``mmf_msgs/MissionObjects`` (ids, kinds, north, east) as live objects; another type gives none."""
    ids, kinds, norths, easts = (getattr(msg, name, None) for name in ("ids", "kinds", "north", "east"))
    if ids is None or kinds is None or norths is None or easts is None:
        return []
    return [
        LiveObject(str(i), str(k), float(n), float(e)) for i, k, n, e in zip(ids, kinds, norths, easts, strict=False)
    ]


class VehicleWatch:
    """Subscribes to a live vehicle's heartbeat, mission objects and markers for ``target``.

    Args:
        link_spec: the vehicle's link file (its heartbeat and objects sections).
        target: receives what arrives.
        markers_topic: the RViz markers (``visualization_msgs/MarkerArray``) the vehicle side publishes.
    """

    def __init__(self, link_spec: LinkSpec, target: WatchTarget, markers_topic: str = MARKERS_TOPIC) -> None:
        self.link_spec = link_spec
        self.target = target
        self.markers_topic = markers_topic
        self._markers: dict[tuple[str, int], Shape] = {}
        self._lock = threading.Lock()
        self._subscribers: list[Any] = []

    def open(self) -> None:
        """Subscribe; the link must have started this process's node (``Ros1MissionLink.open``)."""
        import rospy
        from visualization_msgs.msg import MarkerArray

        spec = self.link_spec.file
        dirs = (self.link_spec.messages_dir,) if self.link_spec.messages_dir is not None else ()
        if spec.heartbeat is not None:  # a link without one has no pose to draw (open_live_feed refuses it)
            heartbeat = message_class(spec.heartbeat.type, dirs)
            self._subscribers.append(
                rospy.Subscriber(spec.heartbeat.topic, heartbeat, self._on_heartbeat, queue_size=10)
            )
        if isinstance(spec, TopicLinkFile) and spec.objects is not None:  # an action link has no objects topic
            objects = message_class(spec.objects.type, dirs)
            self._subscribers.append(rospy.Subscriber(spec.objects.topic, objects, self._on_objects, queue_size=10))
        self._subscribers.append(rospy.Subscriber(self.markers_topic, MarkerArray, self._on_markers, queue_size=2))

    def close(self) -> None:
        """Unsubscribe."""
        while self._subscribers:
            self._subscribers.pop().unregister()

    def _on_heartbeat(self, msg: Any) -> None:
        self.target.heartbeat()
        pose = getattr(getattr(msg, "pose", None), "pose", None)
        if pose is None:
            return  # a heartbeat that is no odometry: alive, but nowhere to draw
        ned = is_ned(msg.header.frame_id)
        north, east = north_east(pose.position.x, pose.position.y, ned)
        self.target.odometry(msg.header.stamp.to_sec(), north, east, yaw_of(pose.orientation, ned))

    def _on_objects(self, msg: Any) -> None:
        self.target.objects(live_objects(msg))

    def _on_markers(self, msg: Any) -> None:
        with self._lock:
            for marker in msg.markers:
                if marker.action == _DELETE_ALL:
                    self._markers.clear()
                elif marker.action == _DELETE:
                    self._markers.pop((marker.ns, marker.id), None)
                else:
                    self._markers[(marker.ns, marker.id)] = marker_shape(marker)
            shapes = list(self._markers.values())
        self.target.shapes(shapes)
