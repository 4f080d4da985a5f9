"""The console over a live vehicle (`mmf serve VEHICLE --ros`): its map from what it publishes, and its link.

A transport's watch (``link.ros1.watch.VehicleWatch``) hands this module what the vehicle side publishes, in
neutral form: odometry, mission objects and the map's shapes (``link.live``: x north, y east). ``LiveFeed``
draws them as the same ``Scene`` shapes a plugin's ``describe_scene`` returns, pushes the vehicle's pose to the
browsers as it moves and the whole map when it changes, and ``LinkLiveness`` turns silence on the heartbeat
topic into the manager's ``link_lost`` and ``link_back`` events. Nothing here knows a vehicle or a transport.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from mmframework.link.live import LiveObject
from mmframework.link.live import Shape as LiveShape
from mmframework.scene import Circle, Line, Marker, Polygon, Scene, Shape

from .hub import ConsoleHub

POSE_PERIOD_S = 0.05
"""Shortest time between two pose updates to the browsers (20 a second at most)."""
SCENE_PERIOD_S = 1.0
"""The whole map goes out when it changed, and with the latest pose at least this often while the vehicle moves."""
CHECK_PERIOD_S = 0.05
"""How often the feed's thread looks at the link's silence and at pending updates."""
VEHICLE_COLOUR = "#ffd400"
FOUND_COLOUR = "#39ff14"


class LinkLiveness:
    """Silence on the heartbeat topic, as the manager's ``link_lost`` and ``link_back`` events.

    Times are one monotonic clock's seconds; ``emit`` is the manager's (``MissionManager.emit``).

    Args:
        topic: the heartbeat topic (named in the events).
        link_lost_s: the link file's ``timeouts.link_lost_s``: silence this long means the link is lost.
        emit: records an event (kind, then its fields).
        started: when the watch began listening (silence from the start counts too).
    """

    def __init__(self, topic: str, link_lost_s: float, emit: Callable[..., None], started: float) -> None:
        self.topic = topic
        self.link_lost_s = link_lost_s
        self.emit = emit
        self.started = started
        self.last: float | None = None
        self.lost = False
        self._lock = threading.Lock()

    def heard(self, now: float) -> None:
        """A heartbeat arrived at ``now``."""
        with self._lock:
            was_lost, last = self.lost, self.last
            self.last, self.lost = now, False
        if was_lost:
            silent_since = last if last is not None else self.started
            self.emit("link_back", topic=self.topic, lost_s=round(now - silent_since, 3))

    def check(self, now: float) -> None:
        """Declare the link lost once its silence reaches ``link_lost_s`` (one event per loss)."""
        with self._lock:
            silent = now - (self.last if self.last is not None else self.started)
            newly = not self.lost and silent >= self.link_lost_s
            if newly:
                self.lost = True
            heard = self.last is not None
        if newly:
            self.emit(
                "link_lost", topic=self.topic, silent_s=round(silent, 3), link_lost_s=self.link_lost_s, heard=heard
            )

    def state(self) -> dict[str, str]:
        """The console's link badge: ``status`` (up, lost, waiting) and its ``text``."""
        with self._lock:
            lost, heard = self.lost, self.last is not None
        if lost:
            return {"status": "lost", "text": "link lost"}
        if not heard:
            return {"status": "waiting", "text": f"waiting for {self.topic}"}
        return {"status": "up", "text": "link up"}


@dataclass(frozen=True)
class Pose:
    """The vehicle's latest odometry: where (north, east, m), heading (yaw, rad, clockwise from north), when."""

    north: float
    east: float
    yaw: float
    stamp: float


def css_colour(rgba: tuple[float, float, float, float]) -> str:
    """``#rrggbb``, or ``#rrggbbaa`` when not opaque."""
    r, g, b, a = (max(0, min(255, round(c * 255))) for c in rgba)
    return f"#{r:02x}{g:02x}{b:02x}" + (f"{a:02x}" if a < 255 else "")


def scene_shapes(shape: LiveShape) -> list[Shape]:
    """One of the vehicle's map shapes (x north, y east) as scene shapes (x east, y north)."""
    points = [(east, north) for north, east in shape.points]
    colour = css_colour(shape.color)
    legend = shape.name.split("/")[0].replace("_", " ")
    if shape.kind == "circle" and points:
        return [Circle(center=points[0], radius=max(shape.radius, 1e-3), colour=colour, fill=colour, legend=legend)]
    if shape.kind == "line" and len(points) >= 4 and points[0] == points[-1]:
        return [Polygon(points=points[:-1], colour=colour, width=2, legend=legend, label=legend)]
    if shape.kind == "line" and len(points) >= 2:
        return [Line(points=points, colour=colour, width=1.2, layer=1, legend=legend)]
    return [Marker(at=p, fill=colour, colour=colour, size=7, layer=2, legend=legend, label=legend) for p in points]


def grid_step(span: float) -> float:
    """About ten grid lines across ``span``, at a round number."""
    raw = span / 10
    magnitude = 10 ** math.floor(math.log10(raw)) if raw > 0 else 1.0
    return next(m * magnitude for m in (1, 2, 5, 10) if m * magnitude >= raw)


class LiveScene:
    """The map of a live vehicle from its messages: the map's shapes, the objects found and the vehicle's pose.

    Args:
        title: the map's title.
        vehicle: the vehicle's name (the legend of its marker).
    """

    def __init__(self, title: str, vehicle: str) -> None:
        self.title = title
        self.vehicle = vehicle
        self._lock = threading.Lock()
        self._shapes: list[Shape] = []
        self._objects: list[Shape] = []
        self._pose: Pose | None = None
        self.version = 0
        """Bumped when the shapes or the objects change (not the pose)."""

    def set_shapes(self, shapes: Sequence[LiveShape]) -> None:
        """The vehicle side's whole map, as it published it last."""
        drawn = [s for shape in shapes for s in scene_shapes(shape)]
        with self._lock:
            if drawn != self._shapes:
                self._shapes = drawn
                self.version += 1

    def set_objects(self, objects: Sequence[LiveObject]) -> None:
        """The mission objects the vehicle knows now."""
        drawn: list[Shape] = [
            Marker(
                at=(o.east, o.north),
                symbol="diamond",
                fill=o.kind if o.kind.isalpha() else "#ffffff",  # a kind is a colour name for Zeno's buoys
                colour=FOUND_COLOUR,
                width=2,
                size=9,
                layer=2,
                legend="object found",
                label=f"{o.kind} ({o.id})",
            )
            for o in objects
        ]
        with self._lock:
            if drawn != self._objects:
                self._objects = drawn
                self.version += 1

    def set_pose(self, pose: Pose) -> bool:
        """The latest odometry; whether the vehicle moved or turned."""
        with self._lock:
            old, self._pose = self._pose, pose
        return old is None or (old.north, old.east, old.yaw) != (pose.north, pose.east, pose.yaw)

    @property
    def pose(self) -> Pose | None:
        with self._lock:
            return self._pose

    def vehicle_marker(self) -> Marker | None:
        """The vehicle's arrow at its latest pose (None before any odometry)."""
        pose = self.pose
        if pose is None:
            return None
        return Marker(
            at=(pose.east, pose.north),
            symbol="arrow",
            # Yaw turns clockwise from north; a scene heading counter-clockwise from east.
            heading=90.0 - math.degrees(pose.yaw),
            fill=VEHICLE_COLOUR,
            colour="black",
            size=10,
            layer=3,
            legend=self.vehicle,
            label=self.vehicle,
        )

    def scene(self) -> Scene:
        """The map now; the vehicle's arrow, when there is one, is the last shape."""
        with self._lock:
            shapes: list[Shape] = [*self._shapes, *self._objects]
        vehicle = self.vehicle_marker()
        if vehicle is not None:
            shapes.append(vehicle)
        fitted = Scene(shapes=shapes).extent()
        span = max(fitted[2] - fitted[0], fitted[3] - fitted[1])
        return Scene(title=self.title, x_label="east (m)", y_label="north (m)", grid=grid_step(span), shapes=shapes)


class LiveFeed:
    """What a live vehicle publishes, on the console: its map and pose pushed to the browsers, its link's health.

    It is the watch's target (``link.ros1.watch.WatchTarget``). The watch's callbacks (``heartbeat``,
    ``odometry``, ``objects``, ``shapes``) run on the transport's threads and only record; the feed's own
    thread sends: a ``pose`` message as the vehicle moves (at most every
    ``POSE_PERIOD_S``), a ``scene`` message when the map changed, and the link's events through ``liveness``.

    Args:
        scene: the map being drawn.
        liveness: the link's silence watch.
        clock: a monotonic clock (tests give their own).
    """

    def __init__(self, scene: LiveScene, liveness: LinkLiveness, clock: Callable[[], float] = time.monotonic) -> None:
        self.hub: ConsoleHub | None = None
        self.live_scene = scene
        self.liveness = liveness
        self.clock = clock
        self._closing = threading.Event()
        # Held while the link's events may be emitted: once close() has had it, none reach a closed session log.
        self._emitting = threading.Lock()
        self._wake = threading.Event()
        self._pose_due = False
        self._sent_version = -1
        self._sent_pose_at = -math.inf
        self._sent_scene_at = -math.inf
        self._link_status = ""
        self._thread = threading.Thread(target=self._run, name="mmf-live-feed", daemon=True)

    # ------------------------------------------------------------------ the watch's side (transport threads)

    def heartbeat(self) -> None:
        """The heartbeat topic spoke."""
        with self._emitting:
            if not self._closing.is_set():
                self.liveness.heard(self.clock())

    def odometry(self, stamp: float, north: float, east: float, yaw: float) -> None:
        """The vehicle's odometry (``stamp``: when the vehicle sent it, wall-clock seconds)."""
        if self.live_scene.set_pose(Pose(north, east, yaw, stamp)):
            self._pose_due = True
            self._wake.set()

    def objects(self, objects: Sequence[LiveObject]) -> None:
        """The mission objects, after they changed."""
        self.live_scene.set_objects(objects)
        self._wake.set()

    def shapes(self, shapes: Sequence[LiveShape]) -> None:
        """The vehicle side's map."""
        self.live_scene.set_shapes(shapes)
        self._wake.set()

    # ------------------------------------------------------------------ the console's side

    def scene(self) -> Scene:
        """The map now (the console's state carries it)."""
        return self.live_scene.scene()

    def link_state(self) -> dict[str, str]:
        """The link badge."""
        return self.liveness.state()

    def start(self, hub: ConsoleHub) -> None:
        """Start sending to ``hub`` (what arrived before is drawn then)."""
        self.hub = hub
        self._thread.start()

    def close(self) -> None:
        """Stop sending and emitting, before the manager closes (the watch is closed by its owner); idempotent."""
        with self._emitting:
            self._closing.set()
        self._wake.set()
        if self._thread.is_alive():
            self._thread.join(5)

    def _run(self) -> None:
        while not self._closing.is_set():
            self._wake.wait(CHECK_PERIOD_S)
            self._wake.clear()
            now = self.clock()
            with self._emitting:
                if self._closing.is_set():
                    return
                self.liveness.check(now)
            link = self.liveness.state()
            version = self.live_scene.version
            moving = self._pose_due
            if (
                version != self._sent_version
                or link["status"] != self._link_status
                or (moving and now - self._sent_scene_at >= SCENE_PERIOD_S)
            ):
                self._send_scene(now, version, link)
            elif moving and now - self._sent_pose_at >= POSE_PERIOD_S:
                self._send_pose(now)

    def _send_scene(self, now: float, version: int, link: dict[str, str]) -> None:
        self._pose_due = False
        self._sent_version, self._link_status = version, link["status"]
        self._sent_scene_at = self._sent_pose_at = now
        # No odometry stamp: the pose in a scene sent for a new map or link status may be old (seconds, once
        # the link is lost), so only pose messages are timed (the page's odometry-to-page latency).
        self._publish({"type": "scene", "scene": self.live_scene.scene().to_json_dict(), "link": link})

    def _publish(self, message: dict[str, Any]) -> None:
        if self.hub is not None:
            self.hub.publish(message)

    def _send_pose(self, now: float) -> None:
        self._pose_due = False
        self._sent_pose_at = now
        pose, marker = self.live_scene.pose, self.live_scene.vehicle_marker()
        if pose is None or marker is None:
            return
        self._publish({"type": "pose", "vehicle": marker.model_dump(mode="json"), "stamp": pose.stamp})
