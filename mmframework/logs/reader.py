"""Ingest any ROS 1 or ROS 2 bag into mission events, results and a memory update."""

from __future__ import annotations

import re
from contextlib import ExitStack
from dataclasses import dataclass, field
from os import fspath
from pathlib import Path
from typing import TYPE_CHECKING, Literal

from rosbags.highlevel import AnyReader, AnyReaderError
from rosbags.rosbag1 import Reader as Reader1
from rosbags.rosbag1 import ReaderError as ReaderError1
from rosbags.rosbag2 import Reader as Reader2
from rosbags.rosbag2 import ReaderError as ReaderError2
from rosbags.serde import SerdeError
from rosbags.typesys import TypesysError

from mmframework.logs.errors import BagError
from mmframework.logs.events import BagFormat, IngestResult, MissionEvent, MissionResult
from mmframework.logs.levels import level_from_ros1, level_from_ros2
from mmframework.logs.mission_status import (
    MISSION_STATUS_TOPIC,
    MISSION_STATUS_TYPE,
    standard_typestore,
)

if TYPE_CHECKING:
    from collections.abc import Iterator
    from os import PathLike

    from rosbags.interfaces import Connection
    from rosbags.typesys.store import Typestore

LOG_TOPICS = frozenset({"/rosout", "/rosout_agg"})
ROS1_LOG_TYPE = "rosgraph_msgs/msg/Log"
ROS2_LOG_TYPE = "rcl_interfaces/msg/Log"
_STORAGE_FORMATS: dict[str, BagFormat] = {".mcap": "ros2-mcap", ".db3": "ros2-sqlite3"}
_STORAGE_IDS: dict[str, BagFormat] = {"mcap": "ros2-mcap", "sqlite3": "ros2-sqlite3"}

# Errors rosbags raises for unreadable files; corrupt input can also surface as
# plain decoding errors from its parsers, which are reported the same way.
_READ_ERRORS = (
    AnyReaderError,
    ReaderError1,
    ReaderError2,
    SerdeError,
    TypesysError,
    OSError,
    EOFError,
    ValueError,
    KeyError,
    IndexError,
)
# Decoding one message with wrong definitions fails in assorted ways.
_DECODE_ERRORS = (AnyReaderError, SerdeError, AttributeError, TypeError, *_READ_ERRORS)


@dataclass(frozen=True, slots=True)
class _Source:
    """What to open for a user-given path."""

    format: BagFormat
    paths: tuple[Path, ...]
    # Storage files of a ROS 2 folder, read directly if its metadata.yaml misleads.
    storage_files: tuple[Path, ...] = ()


@dataclass(slots=True)
class _Collected:
    """Mutable accumulator filled while iterating a bag."""

    events: list[tuple[int, int, MissionEvent]] = field(default_factory=list)
    results: list[tuple[int, int, MissionResult]] = field(default_factory=list)
    topics: dict[str, str] = field(default_factory=dict)
    topic_counts: dict[str, int] = field(default_factory=dict)
    read_count: int = 0
    declared_count: int = 0
    used_fallback: bool = False
    notes: list[str] = field(default_factory=list)


class _Decoder:
    """Decode with the bag's embedded definitions, falling back to a standard store."""

    def __init__(self, embedded: Typestore | None, ros_version: Literal[1, 2]) -> None:
        self.embedded = embedded
        self.ros_version = ros_version
        self.fallback: Typestore | None = None
        self.broken: set[str] = set()  # msgtypes whose embedded definition failed

    def _standard(self) -> Typestore:
        if self.fallback is None:
            self.fallback = standard_typestore(self.ros_version)
        return self.fallback

    def _decode_with(self, store: Typestore, raw: bytes, msgtype: str) -> object:
        if self.ros_version == 1:
            return store.deserialize_ros1(raw, msgtype)
        return store.deserialize_cdr(raw, msgtype)

    def decode[T](self, raw: bytes, msgtype: str, extract: _Extract[T]) -> T:
        """Decode and extract fields; a failure on embedded definitions retries the standard ones."""
        if self.embedded is not None and msgtype not in self.broken:
            try:
                return extract(self._decode_with(self.embedded, raw, msgtype))
            except _DECODE_ERRORS:
                self.broken.add(msgtype)
        return extract(self._decode_with(self._standard(), raw, msgtype))

    @property
    def used_fallback(self) -> bool:
        return self.fallback is not None


type _Extract[T] = _ExtractFn[T]


class _ExtractFn[T]:
    """Typed callable wrapper (kept tiny so mypy can check the extractors)."""

    def __init__(self, fn: object) -> None:
        self.fn = fn

    def __call__(self, message: object) -> T:
        return self.fn(message)  # type: ignore[operator,no-any-return]


def _stamp_ns(message: object) -> int:
    stamp = getattr(message, "stamp", None)
    if stamp is None:
        stamp = message.header.stamp  # type: ignore[attr-defined]
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)
