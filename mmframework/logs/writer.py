"""Write mission logs as ROS 1 or ROS 2 bags, atomically."""

from __future__ import annotations

import math
import shutil
import tempfile
from contextlib import suppress
from pathlib import Path
from typing import TYPE_CHECKING, get_args

import numpy as np
from rosbags.rosbag1 import Writer as Writer1
from rosbags.rosbag1 import WriterError as WriterError1
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer as Writer2
from rosbags.rosbag2 import WriterError as WriterError2
from rosbags.typesys.stores.ros1_noetic import builtin_interfaces__msg__Time as Time1
from rosbags.typesys.stores.ros1_noetic import rosgraph_msgs__msg__Log as Log1
from rosbags.typesys.stores.ros1_noetic import std_msgs__msg__Header as Header1
from rosbags.typesys.stores.ros2_humble import builtin_interfaces__msg__Time as Time2
from rosbags.typesys.stores.ros2_humble import geometry_msgs__msg__Point as Point
from rosbags.typesys.stores.ros2_humble import geometry_msgs__msg__Pose as Pose
from rosbags.typesys.stores.ros2_humble import geometry_msgs__msg__PoseWithCovariance as PoseWithCovariance
from rosbags.typesys.stores.ros2_humble import geometry_msgs__msg__Quaternion as Quaternion
from rosbags.typesys.stores.ros2_humble import geometry_msgs__msg__Twist as Twist
from rosbags.typesys.stores.ros2_humble import geometry_msgs__msg__TwistWithCovariance as TwistWithCovariance
from rosbags.typesys.stores.ros2_humble import geometry_msgs__msg__Vector3 as Vector3
from rosbags.typesys.stores.ros2_humble import nav_msgs__msg__Odometry as Odometry
from rosbags.typesys.stores.ros2_humble import rcl_interfaces__msg__Log as Log2
from rosbags.typesys.stores.ros2_humble import std_msgs__msg__Header as Header2

from mmframework.logs.errors import BagError
from mmframework.logs.levels import ROS1_LEVELS, ROS2_LEVELS, normalize_level
from mmframework.logs.mission_events import BagFormat
from mmframework.logs.mission_status import (
    MISSION_STATUS_TOPIC,
    MISSION_STATUS_TYPE,
    standard_typestore,
)

if TYPE_CHECKING:
    from collections.abc import Iterable
    from os import PathLike
    from types import TracebackType
    from typing import Literal, Self

    from rosbags.interfaces import Connection

ROSOUT_TOPIC = "/rosout"
ODOM_TOPIC = "/odom"
ROS2_BAG_VERSION: Literal[8] = 8  # read by Jazzy; rosbags 0.11 writes only 8 or 9
_STORAGE_SUFFIX = {"ros2-mcap": ".mcap", "ros2-sqlite3": ".db3"}


def _split_ns(time_ns: int) -> tuple[int, int]:
    sec, nanosec = divmod(time_ns, 1_000_000_000)
    return sec, nanosec


class BagWriter:
    """Context manager that records mission logs into a new bag.

    ROS 1 writes a ``.bag`` file. ROS 2 writes a bag folder with
    ``metadata.yaml``, or a bare storage file when ``path`` ends in ``.mcap``
    (``ros2-mcap``) or ``.db3`` (``ros2-sqlite3``). Output is built in a hidden
    temporary folder next to ``path`` and renamed into place only on success,
    so a crash never leaves a half-written bag behind.

    Example:
        >>> with BagWriter("run.bag", format="ros1") as bag:  # doctest: +SKIP
        ...     bag.log(1_000, "INFO", "/manager", "Mission 1 started.")
    """

    def __init__(self, path: str | PathLike[str], format: BagFormat = "ros2-mcap") -> None:
        """Prepare a writer; nothing is created until :meth:`open`.

        Args:
            path: Target bag path; it must not exist yet.
            format: ``ros2-mcap`` (default), ``ros2-sqlite3`` or ``ros1``.

        Raises:
            BagError: Unknown format, wrong suffix, or the target exists.
        """
        self.path = Path(path)
        if format not in get_args(BagFormat):
            msg = f"Unknown bag format {format!r} for {self.path}; expected ros1, ros2-mcap or ros2-sqlite3."
            raise BagError(msg)
        self.format: BagFormat = format
        suffix = self.path.suffix.lower()
        if format == "ros1" and suffix != ".bag":
            msg = f"ROS 1 bag path must end in .bag: {self.path}"
            raise BagError(msg)
        if format != "ros1" and suffix in {".bag", ".mcap", ".db3"} and suffix != _STORAGE_SUFFIX[format]:
            msg = f"Suffix {suffix!r} does not match format {format}: {self.path}"
            raise BagError(msg)
        self._check_target_free()
        self._ros_version: Literal[1, 2] = 1 if format == "ros1" else 2
        self._typestore = standard_typestore(self._ros_version)
        self._tmpdir: Path | None = None
        self._writer: Writer1 | Writer2 | None = None
        self._connections: dict[str, Connection] = {}

    # -- lifecycle -----------------------------------------------------------

    def _check_target_free(self) -> None:
        if self.path.exists() or self.path.is_symlink():
            msg = f"Refusing to overwrite existing bag: {self.path}"
            raise BagError(msg)

    @property
    def _bare_storage(self) -> bool:
        return self._ros_version == 2 and self.path.suffix.lower() == _STORAGE_SUFFIX[self.format]

    def _inner_path(self) -> Path:
        """Path of the bag inside the temporary folder, named as rosbags expects."""
        assert self._tmpdir is not None
        if self._bare_storage:
            # rosbags names the storage file after its folder: <stem>/<stem>.mcap
            return self._tmpdir / self.path.stem
        return self._tmpdir / self.path.name

    def open(self) -> None:
        """Create the temporary output and open the rosbags writer.

        Raises:
            BagError: Already open, target exists, or the folder is not writable.
        """
        if self._writer is not None:
            msg = f"Bag writer already open: {self.path}"
            raise BagError(msg)
        self._check_target_free()
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._tmpdir = Path(tempfile.mkdtemp(prefix=f".{self.path.name}.", suffix=".partial", dir=self.path.parent))
            inner = self._inner_path()
            if self._ros_version == 1:
                self._writer = Writer1(inner)
            else:
                plugin = StoragePlugin.MCAP if self.format == "ros2-mcap" else StoragePlugin.SQLITE3
                self._writer = Writer2(inner, version=ROS2_BAG_VERSION, storage_plugin=plugin)
            self._writer.open()
        except (OSError, WriterError1, WriterError2) as err:
            self._discard()
            msg = f"Cannot create bag {self.path}: {err}"
            raise BagError(msg) from None

    def close(self) -> Path:
        """Finish the bag and move it to its target path.

        Returns:
            The final bag path.

        Raises:
            BagError: Not open, or finishing/renaming failed (nothing is left behind).
        """
        writer = self._require_open()
        try:
            writer.close()
            self._writer = None
            inner = self._inner_path()
            if self._bare_storage:
                inner = inner / f"{self.path.stem}{_STORAGE_SUFFIX[self.format]}"
            self._check_target_free()
            inner.rename(self.path)
        except (OSError, WriterError1, WriterError2) as err:
            msg = f"Cannot finish bag {self.path}: {err}"
            raise BagError(msg) from None
        finally:
            self._discard()
        return self.path

    def abort(self) -> None:
        """Drop everything written so far; the target path is never created."""
        self._discard()

    def _discard(self) -> None:
        writer, self._writer = self._writer, None
        if writer is not None:
            # Cleanup runs while another error propagates; it must not replace it.
            with suppress(Exception):
                writer.abort()
        tmpdir, self._tmpdir = self._tmpdir, None
        if tmpdir is not None:
            shutil.rmtree(tmpdir, ignore_errors=True)
        self._connections.clear()

    def __enter__(self) -> Self:
        """Open the writer."""
        self.open()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc_val: BaseException | None,
        exc_tb: TracebackType | None,
    ) -> Literal[False]:
        """Finish the bag, or discard it if the block raised."""
        if exc_type is None:
            self.close()
        else:
            self.abort()
        return False

    def _require_open(self) -> Writer1 | Writer2:
        if self._writer is None:
            msg = f"Bag writer is not open: {self.path}"
            raise BagError(msg)
        return self._writer

    # -- messages ------------------------------------------------------------

    def _write(self, topic: str, msgtype: str, time_ns: int, message: object) -> None:
        writer = self._require_open()
        if time_ns < 0:
            msg = f"Negative timestamp {time_ns} for {topic} in {self.path}"
            raise ValueError(msg)
        connection = self._connections.get(topic)
        if connection is None:
            # Both writers derive msgdef and md5/RIHS01 hash from the typestore.
            connection = writer.add_connection(topic, msgtype, typestore=self._typestore)
            self._connections[topic] = connection
        if self._ros_version == 1:
            data = self._typestore.serialize_ros1(message, msgtype)
        else:
            data = self._typestore.serialize_cdr(message, msgtype)
        writer.write(connection, time_ns, data)

    def _time(self, time_ns: int) -> Time1 | Time2:
        sec, nanosec = _split_ns(time_ns)
        return Time1(sec=sec, nanosec=nanosec) if self._ros_version == 1 else Time2(sec=sec, nanosec=nanosec)

    def _header(self, time_ns: int, frame: str) -> Header1 | Header2:
        sec, nanosec = _split_ns(time_ns)
        if self._ros_version == 1:
            return Header1(seq=0, stamp=Time1(sec=sec, nanosec=nanosec), frame_id=frame)
        return Header2(stamp=Time2(sec=sec, nanosec=nanosec), frame_id=frame)

    def log(
        self,
        time_ns: int,
        level: str,
        node: str,
        text: str,
        *,
        file: str = "",
        function: str = "",
        line: int = 0,
    ) -> None:
        """Write a log line to ``/rosout``.

        Args:
            time_ns: Time in ns (bag time and message stamp).
            level: DEBUG, INFO, WARN (WARNING), ERROR or FATAL.
            node: Logging node name.
            text: Log text.
            file: Source file, optional.
            function: Source function, optional.
            line: Source line, optional.

        Raises:
            ValueError: Unknown level or negative time.
            BagError: Writer not open.
        """
        name = normalize_level(level)
        sec, nanosec = _split_ns(time_ns)
        message: Log1 | Log2
        if self._ros_version == 1:
            message = Log1(
                header=Header1(seq=0, stamp=Time1(sec=sec, nanosec=nanosec), frame_id=""),
                level=ROS1_LEVELS[name],
                name=node,
                msg=text,
                file=file,
                function=function,
                line=line,
                topics=[],
            )
            self._write(ROSOUT_TOPIC, "rosgraph_msgs/msg/Log", time_ns, message)
        else:
            message = Log2(
                stamp=Time2(sec=sec, nanosec=nanosec),
                level=ROS2_LEVELS[name],
                name=node,
                msg=text,
                file=file,
                function=function,
                line=line,
            )
            self._write(ROSOUT_TOPIC, "rcl_interfaces/msg/Log", time_ns, message)

    def odometry(
        self,
        time_ns: int,
        x: float,
        y: float,
        yaw: float,
        vx: float = 0.0,
        vy: float = 0.0,
        frame: str = "odom",
        *,
        z: float = 0.0,
        yaw_rate: float = 0.0,
        child_frame: str = "base_link",
    ) -> None:
        """Write a planar vehicle state to ``/odom`` as ``nav_msgs/msg/Odometry``.

        Args:
            time_ns: Time in ns.
            x: Position along the frame's x axis, metres.
            y: Position along the frame's y axis, metres.
            yaw: Heading in radians, stored as a quaternion about z.
            vx: Linear velocity along the body x axis, m/s.
            vy: Linear velocity along the body y axis, m/s.
            frame: ``header.frame_id``.
            z: Position along z (depth sign per the frame's convention), metres.
            yaw_rate: Angular velocity about z, rad/s.
            child_frame: ``child_frame_id`` (the body frame of the twist).

        Raises:
            BagError: Writer not open.
        """
        half = yaw / 2.0
        # nav_msgs/Odometry has the same fields in ROS 1 and ROS 2; only the
        # Header differs, so the ROS 2 classes serve both with the right header.
        message = Odometry(
            header=self._header(time_ns, frame),  # type: ignore[arg-type]
            child_frame_id=child_frame,
            pose=PoseWithCovariance(
                pose=Pose(
                    position=Point(x=x, y=y, z=z),
                    orientation=Quaternion(x=0.0, y=0.0, z=math.sin(half), w=math.cos(half)),
                ),
                covariance=np.zeros(36, dtype=np.float64),
            ),
            twist=TwistWithCovariance(
                twist=Twist(
                    linear=Vector3(x=vx, y=vy, z=0.0),
                    angular=Vector3(x=0.0, y=0.0, z=yaw_rate),
                ),
                covariance=np.zeros(36, dtype=np.float64),
            ),
        )
        self._write(ODOM_TOPIC, "nav_msgs/msg/Odometry", time_ns, message)

    def mission_status(
        self,
        time_ns: int,
        tag: str,
        mission_id: int,
        status: str,
        reason: str = "",
        buoys_found: Iterable[str] = (),
    ) -> None:
        """Write a ``mmf_msgs/msg/MissionStatus`` to ``/mission_status``.

        Args:
            time_ns: Time in ns.
            tag: Mission tag, e.g. ``make move black A``.
            mission_id: Numeric mission id (uint32).
            status: SUCCESS, FAILURE, ABORTED, RUNNING, ... (stored upper-case).
            reason: Why the status was reached, optional.
            buoys_found: Colours of the buoys found so far.

        Raises:
            BagError: Writer not open.
        """
        cls = self._typestore.types[MISSION_STATUS_TYPE]
        message = cls(
            header=self._header(time_ns, ""),
            mission_tag=tag,
            mission_id=mission_id,
            status=status.strip().upper(),
            reason=reason,
            buoys_found=list(buoys_found),
        )
        self._write(MISSION_STATUS_TOPIC, MISSION_STATUS_TYPE, time_ns, message)
