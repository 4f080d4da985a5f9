"""What both ROS 1 mission links share: the node, the tracker, the heartbeat, the vehicle's log lines.

``Ros1MissionLink`` (topics) and ``Ros1ActionLink`` (actionlib) differ in how a mission starts and ends; the
rest of a link's life is here, so a fix to it reaches both.
"""

from __future__ import annotations

import os
import time
from typing import Any

from mmframework.link.spec import LinkSpec
from mmframework.link.tracker import MissionTracker
from mmframework.logs.levels import Level
from mmframework.logs.mission_events import MissionEvent

from .messages import message_class

ROS_LEVELS: dict[int, Level] = {1: "DEBUG", 2: "INFO", 4: "WARN", 8: "ERROR", 16: "FATAL"}


def stamp_ns(msg: Any) -> int:
    """The message's header stamp in ns, or now when it has none."""
    header = getattr(msg, "header", None)
    stamp = getattr(header, "stamp", None)
    return int(stamp.to_nsec()) if stamp is not None else time.time_ns()


def log_event(link_spec: LinkSpec, msg: Any) -> MissionEvent | None:
    """A ``rosgraph_msgs/Log`` as a mission event, or None for a node the link file does not list."""
    nodes = link_spec.file.log.nodes
    if nodes is not None and msg.name not in nodes:
        return None
    return MissionEvent(stamp_ns(msg), ROS_LEVELS.get(int(msg.level), "INFO"), msg.name, msg.msg, "/rosout")


class Ros1LinkBase:
    """The shared part of a ROS 1 ``MissionLink``; subclasses open their topics or action client.

    Args:
        link_spec: the vehicle's link file.
        node_name: base name of this manager's node (made unique per process).
    """

    def __init__(self, link_spec: LinkSpec, node_name: str) -> None:
        self.link_spec = link_spec
        self.node_name = node_name
        self.tracker = MissionTracker(link_spec.file.timeouts)
        self._last_heartbeat: float | None = None
        self._opened = False

    def _cls(self, type_name: str) -> Any:
        return message_class(type_name, self.link_spec.message_dirs)

    def _init_node(self) -> None:
        """This manager's node, named per process, and the subscription to the vehicle's log lines."""
        import rospy
        from rosgraph_msgs.msg import Log

        rospy.init_node(f"{self.node_name}_{os.getpid()}", disable_signals=True, disable_rosout=False)
        rospy.Subscriber(self.link_spec.file.log.topic, Log, self._on_log, queue_size=1000)
        self._opened = True

    def close(self) -> None:
        """Shut the node down."""
        if self._opened:
            import rospy

            rospy.signal_shutdown("manager closed")
            self._opened = False

    def notes(self) -> list[str]:
        """Notes since the last call (dead nodes cleaned up, unknown mission ids or result words, ...)."""
        return self.tracker.notes()

    # ------------------------------------------------------------------ callbacks (rospy threads)

    def _on_heartbeat(self, _msg: Any) -> None:
        self._last_heartbeat = time.monotonic()

    def _on_log(self, msg: Any) -> None:
        event = log_event(self.link_spec, msg)
        if event is None:
            return
        with self.tracker.lock:
            if self.tracker.current is not None:
                self.tracker.add_event(self.tracker.current, event)


__all__ = ["ROS_LEVELS", "Ros1LinkBase", "log_event", "stamp_ns"]
