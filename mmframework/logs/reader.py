"""Ingest any ROS 1 or ROS 2 bag into mission events, results and a memory update."""

from __future__ import annotations

import heapq
import re
import struct
from contextlib import ExitStack
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal, TypeVar

from rosbags.highlevel import AnyReader, AnyReaderError
from rosbags.rosbag1 import Reader as Reader1
from rosbags.rosbag1 import ReaderError as ReaderError1
from rosbags.rosbag2 import Reader as Reader2
from rosbags.rosbag2 import ReaderError as ReaderError2
from rosbags.serde import SerdeError
from rosbags.typesys import TypesysError

from mmframework.errors import shorten
from mmframework.fileio import input_problem
from mmframework.logs.errors import BagError
from mmframework.logs.levels import level_from_ros1, level_from_ros2
from mmframework.logs.mission_events import BagFormat, IngestResult, MissionEvent, MissionResult
from mmframework.logs.mission_status import MISSION_STATUS_TYPE, standard_typestore

if TYPE_CHECKING:
    from collections.abc import Callable, Iterable, Iterator, Sequence
    from os import PathLike

    from rosbags.interfaces import Connection
    from rosbags.typesys.store import Typestore

T = TypeVar("T")

LOG_TOPICS = frozenset({"/rosout", "/rosout_agg"})
ROS1_LOG_TYPE = "rosgraph_msgs/msg/Log"
ROS2_LOG_TYPE = "rcl_interfaces/msg/Log"
_LOG_TYPES = frozenset({ROS1_LOG_TYPE, ROS2_LOG_TYPE})
_STORAGE_FORMATS: dict[str, BagFormat] = {".mcap": "ros2-mcap", ".db3": "ros2-sqlite3"}
_STORAGE_IDS: dict[str, BagFormat] = {"mcap": "ros2-mcap", "sqlite3": "ros2-sqlite3"}
MAX_BAG_BYTES = 16 * 1024**3
"""The largest bag file read (16 GiB): far above a mission's log, far below /dev/zero."""

_STORAGE_ID_RE = re.compile(r"^\s*storage_identifier:\s*['\"]?(\w+)", re.MULTILINE)

# rosbags reports unreadable files with its own errors, but corrupt input can
# also escape its parsers as plain decoding errors; all mean "bad file" here.
_READ_ERRORS: tuple[type[Exception], ...] = (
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
# Wrong (e.g. placeholder) definitions can also decode into the wrong shape.
_DECODE_ERRORS: tuple[type[Exception], ...] = (*_READ_ERRORS, AttributeError, TypeError)

_Message = tuple["Connection", int, bytes]


@dataclass(frozen=True, slots=True)
class _Source:
    """What to open for a user-given path."""

    format: BagFormat
    paths: tuple[Path, ...]
    # Storage files of a ROS 2 folder, read directly if its metadata.yaml misleads.
    storage_files: tuple[Path, ...] = ()

    @property
    def ros_version(self) -> Literal[1, 2]:
        return 1 if self.format == "ros1" else 2


@dataclass(slots=True)
class _Collected:
    """Accumulator filled while iterating one bag."""

    events: list[tuple[int, int, MissionEvent]] = field(default_factory=list)
    results: list[tuple[int, int, MissionResult]] = field(default_factory=list)
    topics: dict[str, str] = field(default_factory=dict)
    topic_counts: dict[str, int] = field(default_factory=dict)
    read_count: int = 0
    declared_count: int = 0
    used_fallback: bool = False
    notes: list[str] = field(default_factory=list)


class _Decoder:
    """Decode with the bag's embedded definitions, else with a standard typestore."""

    def __init__(self, embedded: Typestore | None, ros_version: Literal[1, 2]) -> None:
        self.embedded = embedded
        self.ros_version = ros_version
        self.fallback: Typestore | None = None
        self.broken: set[str] = set()  # msgtypes whose embedded definition failed

    def _decode(self, store: Typestore, raw: bytes, msgtype: str) -> object:
        if self.ros_version == 1:
            return store.deserialize_ros1(raw, msgtype)
        return store.deserialize_cdr(raw, msgtype)

    def decode(self, raw: bytes, msgtype: str, extract: Callable[[Any], T]) -> T:
        """Decode ``raw`` and pass it to ``extract``, retrying once with standard types."""
        if self.embedded is not None and msgtype not in self.broken:
            try:
                return extract(self._decode(self.embedded, raw, msgtype))
            except _DECODE_ERRORS:
                self.broken.add(msgtype)
        if self.fallback is None:
            self.fallback = standard_typestore(self.ros_version)
        return extract(self._decode(self.fallback, raw, msgtype))


def _stamp_ns(message: Any) -> int:
    """Return the message's own stamp (ROS 2 Log ``stamp``, else ``header.stamp``)."""
    stamp = getattr(message, "stamp", None)
    if stamp is None:
        stamp = message.header.stamp
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def _require_str(value: object, name: str) -> str:
    if not isinstance(value, str):
        msg = f"field {name} is {type(value).__name__}, not str"
        raise TypeError(msg)
    return value


def _to_event(message: Any, msgtype: str, topic: str, bag_time: int) -> MissionEvent:
    level_value = int(message.level)
    level = level_from_ros1(level_value) if msgtype == ROS1_LOG_TYPE else level_from_ros2(level_value)
    return MissionEvent(
        # Prefer when the line was logged; bag time is only when it was recorded.
        time_ns=_stamp_ns(message) or bag_time,
        level=level,
        node=_require_str(message.name, "name"),
        text=_require_str(message.msg, "msg"),
        topic=topic,
    )


def _to_result(message: Any, bag_time: int) -> MissionResult:
    return MissionResult(
        mission=_require_str(message.mission_tag, "mission_tag"),
        status=_require_str(message.status, "status").strip().upper(),
        time_ns=_stamp_ns(message) or bag_time,
        reason=_require_str(message.reason, "reason"),
        mission_id=int(message.mission_id),
        buoys_found=tuple(_require_str(colour, "buoys_found") for colour in message.buoys_found),
    )


def _consume(
    connections: Iterable[Connection],
    messages: Iterator[_Message],
    decoder: _Decoder,
    acc: _Collected,
) -> None:
    """Count every message; decode only log and mission-status messages."""
    for connection in connections:
        acc.topics.setdefault(connection.topic, connection.msgtype)
        acc.topic_counts.setdefault(connection.topic, 0)
    first_topic: dict[tuple[int, str, str, str], str] = {}
    for seq, (connection, bag_time, raw) in enumerate(messages):
        topic, msgtype = connection.topic, connection.msgtype
        acc.read_count += 1
        acc.topic_counts[topic] = acc.topic_counts.get(topic, 0) + 1
        try:
            if topic in LOG_TOPICS and msgtype in _LOG_TYPES:
                to_event = partial(_to_event, msgtype=msgtype, topic=topic, bag_time=bag_time)
                event = decoder.decode(raw, msgtype, to_event)
                key = (event.time_ns, event.level, event.node, event.text)
                # ROS 1 rosout republishes every /rosout line on /rosout_agg.
                if first_topic.setdefault(key, topic) == topic:
                    acc.events.append((event.time_ns, seq, event))
            elif msgtype == MISSION_STATUS_TYPE:
                result = decoder.decode(raw, msgtype, partial(_to_result, bag_time=bag_time))
                acc.results.append((result.time_ns, seq, result))
        except _DECODE_ERRORS as err:
            msg = f"cannot decode {msgtype} on {topic} at t={bag_time} ns: {err}"
            raise _DecodeError(msg) from None
    acc.used_fallback = acc.used_fallback or decoder.fallback is not None
    if decoder.broken:
        names = ", ".join(sorted(decoder.broken))
        acc.notes.append(f"embedded definitions of {names} unusable; decoded with the standard typestore")


class _DecodeError(Exception):
    """A message failed to decode even with the standard typestore."""


_INGEST_ERRORS: tuple[type[Exception], ...] = (_DecodeError, *_READ_ERRORS)


def _raw_reader(path: Path, ros_version: Literal[1, 2]) -> Reader1 | Reader2:
    return Reader1(path) if ros_version == 1 else Reader2(path)


def _collect(source: _Source, paths: Sequence[Path]) -> _Collected:
    """Read ``paths`` with AnyReader, or with the plain readers if its types fail."""
    acc = _Collected()
    reader = AnyReader(list(paths))
    try:
        reader.open()
    except AnyReaderError as err:
        # If the plain readers open the file, only its type definitions were bad.
        type_error = str(err)
    else:
        try:
            acc.declared_count = reader.message_count
            decoder = _Decoder(reader.typestore, source.ros_version)
            _consume(reader.connections, reader.messages(), decoder, acc)
        finally:
            reader.close()
        return acc

    with ExitStack() as stack:
        readers = [_raw_reader(path, source.ros_version) for path in paths]
        for raw_reader in readers:
            raw_reader.open()
            stack.callback(raw_reader.close)
        acc.declared_count = sum(r.message_count for r in readers)
        acc.used_fallback = True
        acc.notes.append(f"embedded type definitions unusable ({type_error}); used the standard typestore")
        merged = heapq.merge(*(r.messages() for r in readers), key=lambda item: item[1])
        _consume([c for r in readers for c in r.connections], merged, _Decoder(None, source.ros_version), acc)
    return acc


def _folder_format(folder: Path, storage: Sequence[Path]) -> BagFormat:
    text = (folder / "metadata.yaml").read_text("utf-8", errors="replace")
    if (match := _STORAGE_ID_RE.search(text)) and match.group(1) in _STORAGE_IDS:
        return _STORAGE_IDS[match.group(1)]
    if storage:
        return _STORAGE_FORMATS[storage[0].suffix]
    msg = f"Cannot tell the storage format of bag folder {folder}: metadata.yaml names no mcap or sqlite3 storage"
    raise BagError(msg)


def _resolve(path: Path) -> _Source:
    """Check ``path`` and decide how to open it."""
    if not path.exists() and not path.is_symlink():
        msg = f"Bag not found: {path}"
        raise BagError(msg)
    # Looked at without opening: a FIFO would block the reader forever, /dev/zero would never end.
    problem = input_problem(path, "bag", folder_ok=True, limit=MAX_BAG_BYTES)
    if problem is not None:
        msg = f"{path}: {problem}"
        raise BagError(msg)
    if path.is_dir():
        storage = tuple(sorted(p for p in path.iterdir() if p.is_file() and p.suffix in _STORAGE_FORMATS))
        if (path / "metadata.yaml").is_file():
            return _Source(_folder_format(path, storage), (path,), storage)
        if not storage:
            msg = f"Empty bag folder (no metadata.yaml, .mcap or .db3 file): {path}"
            raise BagError(msg)
        formats = {_STORAGE_FORMATS[p.suffix] for p in storage}
        if len(formats) > 1:
            msg = f"Bag folder mixes .mcap and .db3 files and has no metadata.yaml: {path}"
            raise BagError(msg)
        # Without metadata.yaml rosbags refuses the folder; its storage files are bags on their own.
        return _Source(formats.pop(), storage)
    if path.suffix == ".bag":
        fmt: BagFormat = "ros1"
    elif path.suffix in _STORAGE_FORMATS:
        fmt = _STORAGE_FORMATS[path.suffix]
    else:
        msg = (
            f"Unsupported bag file extension {path.suffix or '(none)'!r}: {path} "
            "(expected .bag, .mcap, .db3 or a ROS 2 bag folder)"
        )
        raise BagError(msg)
    if path.stat().st_size == 0:
        msg = f"Bag file is empty (0 bytes): {path}"
        raise BagError(msg)
    return _Source(fmt, (path,))


def describe_reader_error(err: BaseException) -> str:
    """Words for a reader error: rosbags' tuple-wrapped causes unwrapped, codec errors explained, cut short."""
    if isinstance(err, UnicodeDecodeError):
        return f"a name or text field in the bag is not UTF-8 (byte 0x{err.object[err.start]:02x})"
    inner = err.args[0] if len(err.args) == 1 else None
    if isinstance(inner, BaseException):
        return describe_reader_error(inner)
    if isinstance(inner, tuple) and len(inner) == 1:
        inner = inner[0]
    text = str(inner) if isinstance(inner, str) else str(err)
    # rosbags formats some causes as f"...: {exc.args}", which prints "('Could not read uint32.',)".
    text = _TUPLE_ARGS_RE.sub(lambda m: m.group(1), text)
    words = " ".join(text.split())
    if not words:
        return type(err).__name__
    if isinstance(err, (struct.error, TypeError, AssertionError, IndexError, KeyError, ValueError)):
        words = f"{type(err).__name__}: {words}"
    return shorten(words)


_TUPLE_ARGS_RE = re.compile(r"""\(['"](.*?)['"],\)""")


def _memory_update(results: Sequence[MissionResult]) -> dict[str, object]:
    buoys: dict[str, None] = {}  # dicts keep first-seen order
    completed: dict[str, None] = {}
    for result in results:
        buoys.update(dict.fromkeys(b.strip() for b in result.buoys_found if b.strip()))
        if result.status == "SUCCESS":
            completed[result.mission] = None
    return {"buoys_found": list(buoys), "completed_missions": list(completed)}


def ingest_bag(path: str | PathLike[str]) -> IngestResult:
    """Read a bag and turn it into mission events, results and a memory update.

    Accepts a ROS 1 ``.bag`` file, a ROS 2 bag folder (with ``metadata.yaml``),
    or a bare ``.mcap`` / ``.db3`` storage file. Events come from ``/rosout``
    and ``/rosout_agg`` (``rosgraph_msgs/msg/Log`` or ``rcl_interfaces/msg/Log``),
    results from ``mmf_msgs/msg/MissionStatus`` messages; other topics are only
    counted. A valid bag without messages gives an empty result.

    Args:
        path: The bag file or folder.

    Returns:
        The extracted :class:`~mmframework.logs.mission_events.IngestResult`.

    Raises:
        BagError: The path is missing, empty, truncated, not a bag, or has an
            unsupported extension.
    """
    given = Path(path)
    try:
        source = _resolve(given)
        acc = _collect(source, source.paths)
        if source.storage_files and acc.read_count < acc.declared_count:
            # rosbags drops messages whose QoS in metadata.yaml differs from the
            # storage file's (seen in real rosbag2 bags); the files themselves are fine.
            names = ", ".join(p.name for p in source.storage_files)
            note = f"metadata.yaml yielded {acc.read_count} of {acc.declared_count} messages; read {names} directly"
            acc = _collect(source, source.storage_files)
            acc.notes.insert(0, note)
    except BagError:
        raise
    except _INGEST_ERRORS as err:
        msg = f"Cannot read bag {given}: {describe_reader_error(err)}"
        raise BagError(msg) from None
    except Exception as err:  # noqa: BLE001  (rosbags and its decompressors raise many kinds on a damaged file)
        msg = f"Cannot read bag {given}: the file is truncated or damaged ({describe_reader_error(err)})"
        raise BagError(msg) from None

    results = tuple(r for _, _, r in sorted(acc.results, key=lambda item: item[:2]))
    return IngestResult(
        path=str(given),
        format=source.format,
        events=tuple(e for _, _, e in sorted(acc.events, key=lambda item: item[:2])),
        results=results,
        memory_update=_memory_update(results),
        topics=dict(sorted(acc.topics.items())),
        message_count=acc.read_count,
        used_fallback_typestore=acc.used_fallback,
        topic_counts=dict(sorted(acc.topic_counts.items())),
        notes=tuple(acc.notes),
    )
