"""ingest_bag: one-line BagErrors for unreadable input, fallbacks for broken definitions."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest
from rosbags.rosbag1 import Writer as Writer1
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer as Writer2
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.stores.ros1_noetic import builtin_interfaces__msg__Time as Time1
from rosbags.typesys.stores.ros1_noetic import rosgraph_msgs__msg__Log as Log1
from rosbags.typesys.stores.ros1_noetic import std_msgs__msg__Header as Header1
from rosbags.typesys.stores.ros2_humble import builtin_interfaces__msg__Time as Time2
from rosbags.typesys.stores.ros2_humble import rcl_interfaces__msg__Log as Log2

from mmframework.logs.errors import BagError
from mmframework.logs.reader import ingest_bag
from mmframework.logs.writer import BagWriter


def _one_line(err: pytest.ExceptionInfo[BagError]) -> str:
    text = str(err.value)
    assert "\n" not in text
    assert err.value.__cause__ is None
    return text


def _small_bag(path: Path, fmt: str = "ros1") -> Path:
    with BagWriter(path, format=fmt) as bag:  # type: ignore[arg-type]
        for i in range(50):
            bag.log(i, "INFO", "/n", f"line {i} " + "x" * 200)
    return path


def test_missing_path(tmp_path: Path) -> None:
    with pytest.raises(BagError, match=r"^Bag not found: .*nope\.bag$") as err:
        ingest_bag(tmp_path / "nope.bag")
    _one_line(err)


@pytest.mark.parametrize("name", ["empty.bag", "empty.mcap", "empty.db3"])
def test_zero_byte_file(tmp_path: Path, name: str) -> None:
    (tmp_path / name).touch()
    with pytest.raises(BagError, match=rf"^Bag file is empty \(0 bytes\): .*{name}$") as err:
        ingest_bag(tmp_path / name)
    _one_line(err)


@pytest.mark.parametrize(("name", "shown"), [("notes.txt", "'.txt'"), ("bagfile", "'(none)'"), ("a.BAG", "'.BAG'")])
def test_unknown_extension(tmp_path: Path, name: str, shown: str) -> None:
    (tmp_path / name).write_text("hello")
    pattern = rf"^Unsupported bag file extension {re.escape(shown)}: .*{re.escape(name)} \(expected"
    with pytest.raises(BagError, match=pattern) as err:
        ingest_bag(tmp_path / name)
    _one_line(err)


@pytest.mark.parametrize(
    ("name", "match"),
    [
        ("fake.bag", "File magic is invalid"),
        ("fake.mcap", "File magic is invalid"),
        ("fake.db3", "file is not a database"),
    ],
)
def test_text_file_renamed_as_bag(tmp_path: Path, name: str, match: str) -> None:
    (tmp_path / name).write_text("this is a mission log, honest\n" * 20)
    with pytest.raises(BagError, match=rf"^Cannot read bag .*{name}: .*{match}") as err:
        ingest_bag(tmp_path / name)
    _one_line(err)


@pytest.mark.parametrize(("fmt", "name"), [("ros1", "t.bag"), ("ros2-mcap", "t.mcap")])
def test_truncated_written_bag(tmp_path: Path, fmt: str, name: str) -> None:
    data = _small_bag(tmp_path / name, fmt).read_bytes()
    for size in (len(data) // 2, len(data) - 16):
        cut = tmp_path / f"cut{size}" / name
        cut.parent.mkdir()
        cut.write_bytes(data[:size])
        with pytest.raises(BagError, match=rf"^Cannot read bag .*cut{size}/{name}: ") as err:
            ingest_bag(cut)
        _one_line(err)


@pytest.mark.parametrize("name", ["ros1/example.bag", "ros2/talker_mcap/talker.mcap"])
def test_truncated_fixture_copy(fixture_bags: Path, tmp_path: Path, name: str) -> None:
    data = (fixture_bags / name).read_bytes()
    cut = tmp_path / Path(name).name
    cut.write_bytes(data[: len(data) // 3])
    with pytest.raises(BagError, match=rf"^Cannot read bag .*{cut.name}: ") as err:
        ingest_bag(cut)
    _one_line(err)


def test_empty_bag_folder(tmp_path: Path) -> None:
    (tmp_path / "bag").mkdir()
    (tmp_path / "bag" / "README").write_text("nothing here")
    with pytest.raises(BagError, match=r"^Empty bag folder \(no metadata.yaml, .mcap or .db3 file\): .*bag$") as err:
        ingest_bag(tmp_path / "bag")
    _one_line(err)


def test_folder_with_missing_storage_file(tmp_path: Path) -> None:
    folder = _small_bag(tmp_path / "bag", "ros2-mcap")
    (folder / "bag.mcap").unlink()
    with pytest.raises(BagError, match=r"^Cannot read bag .*bag: Some database files are missing") as err:
        ingest_bag(folder)
    _one_line(err)


def test_folder_with_garbage_metadata(tmp_path: Path) -> None:
    folder = _small_bag(tmp_path / "bag", "ros2-sqlite3")
    (folder / "metadata.yaml").write_text("storage_identifier: sqlite3\n: : [unbalanced\n")
    with pytest.raises(BagError, match=r"^Cannot read bag .*bag: ") as err:
        ingest_bag(folder)
    _one_line(err)


def test_folder_without_metadata_reads_storage_file(tmp_path: Path) -> None:
    folder = _small_bag(tmp_path / "bag", "ros2-mcap")
    (folder / "metadata.yaml").unlink()
    result = ingest_bag(folder)
    assert (result.format, result.message_count, len(result.events)) == ("ros2-mcap", 50, 50)


def test_folder_mixing_storages_without_metadata(tmp_path: Path) -> None:
    folder = tmp_path / "mixed"
    folder.mkdir()
    shutil.copy(_small_bag(tmp_path / "a.mcap", "ros2-mcap"), folder / "a.mcap")
    shutil.copy(_small_bag(tmp_path / "b.db3", "ros2-sqlite3"), folder / "b.db3")
    with pytest.raises(BagError, match=r"^Bag folder mixes .mcap and .db3 files and has no metadata.yaml: "):
        ingest_bag(folder)


def test_ros1_unparsable_definition_uses_fallback(tmp_path: Path) -> None:
    # AnyReader refuses to open a bag whose embedded .msg text does not parse.
    path = tmp_path / "broken.bag"
    store = get_typestore(Stores.ROS1_NOETIC)
    _, md5 = store.generate_msgdef("rosgraph_msgs/msg/Log")
    with Writer1(path) as writer:
        conn = writer.add_connection("/rosout", "rosgraph_msgs/msg/Log", msgdef="this is ]] not a msg", md5sum=md5)
        msg = Log1(Header1(0, Time1(3, 4), ""), 8, "/n", "boom", "", "", 0, [])
        writer.write(conn, 5, store.serialize_ros1(msg, "rosgraph_msgs/msg/Log"))
    result = ingest_bag(path)
    assert result.used_fallback_typestore is True
    assert [(e.time_ns, e.level, e.text) for e in result.events] == [(3_000_000_004, "ERROR", "boom")]
    assert "embedded type definitions unusable" in result.notes[0]


def _placeholder_hash() -> str:
    store = get_typestore(Stores.EMPTY)
    store.register(get_types_from_msg("uint8 level", "rcl_interfaces/msg/Log"))
    return store.hash_rihs01("rcl_interfaces/msg/Log")


@pytest.mark.parametrize("consistent_hash", [True, False], ids=["decode-fails", "hash-mismatch"])
def test_ros2_placeholder_definition_uses_fallback(tmp_path: Path, consistent_hash: bool) -> None:
    # Like rosbag2's talker_sqlite3 fixture: the definition parses but is a placeholder.
    # With a matching hash AnyReader opens and decoding fails; otherwise AnyReader refuses to open.
    path = tmp_path / "placeholder"
    store = get_typestore(Stores.ROS2_HUMBLE)
    rihs01 = _placeholder_hash() if consistent_hash else store.hash_rihs01("rcl_interfaces/msg/Log")
    with Writer2(path, version=8, storage_plugin=StoragePlugin.MCAP) as writer:
        conn = writer.add_connection("/rosout", "rcl_interfaces/msg/Log", msgdef="uint8 level", rihs01=rihs01)
        msg = Log2(Time2(1, 2), 40, "/n", "boom", "", "", 0)
        writer.write(conn, 5, store.serialize_cdr(msg, "rcl_interfaces/msg/Log"))
    result = ingest_bag(path)
    assert result.used_fallback_typestore is True
    assert [(e.time_ns, e.level, e.text) for e in result.events] == [(1_000_000_002, "ERROR", "boom")]
    expected_note = "embedded definitions of rcl_interfaces/msg/Log" if consistent_hash else "hash mismatch"
    assert expected_note in " ".join(result.notes)


def test_undecodable_message_is_a_bag_error(tmp_path: Path) -> None:
    path = tmp_path / "garbage.mcap"
    store = get_typestore(Stores.ROS2_HUMBLE)
    with Writer2(tmp_path / "garbage", version=8, storage_plugin=StoragePlugin.MCAP) as writer:
        conn = writer.add_connection("/rosout", "rcl_interfaces/msg/Log", typestore=store)
        writer.write(conn, 5, b"\x00\x01\x00\x00garbage")
    (tmp_path / "garbage" / "garbage.mcap").rename(path)
    with pytest.raises(BagError, match=r"^Cannot read bag .*garbage\.mcap: cannot decode rcl_interfaces/msg/Log on"):
        ingest_bag(path)


def test_rosout_agg_copies_are_dropped(tmp_path: Path) -> None:
    path = tmp_path / "agg.bag"
    store = get_typestore(Stores.ROS1_NOETIC)
    with Writer1(path) as writer:
        rosout = writer.add_connection("/rosout", "rosgraph_msgs/msg/Log", typestore=store)
        agg = writer.add_connection("/rosout_agg", "rosgraph_msgs/msg/Log", typestore=store)
        for i, text in enumerate(["a", "b"]):
            log = Log1(Header1(0, Time1(i + 1, 0), ""), 2, "/n", text, "", "", 0, [])
            raw = store.serialize_ros1(log, "rosgraph_msgs/msg/Log")
            writer.write(rosout, 10 + i, raw)
            writer.write(agg, 20 + i, raw)
        # Only on /rosout_agg (e.g. /rosout was not recorded for this node): kept.
        only = Log1(Header1(0, Time1(5, 0), ""), 4, "/m", "c", "", "", 0, [])
        writer.write(agg, 30, store.serialize_ros1(only, "rosgraph_msgs/msg/Log"))
    result = ingest_bag(path)
    assert [(e.text, e.topic, e.level) for e in result.events] == [
        ("a", "/rosout", "INFO"),
        ("b", "/rosout", "INFO"),
        ("c", "/rosout_agg", "WARN"),
    ]
    assert result.message_count == 5


def test_zero_stamp_falls_back_to_bag_time(tmp_path: Path) -> None:
    path = tmp_path / "nostamp.bag"
    store = get_typestore(Stores.ROS1_NOETIC)
    with Writer1(path) as writer:
        conn = writer.add_connection("/rosout", "rosgraph_msgs/msg/Log", typestore=store)
        for bag_time, text in [(200, "second"), (100, "first")]:
            msg = Log1(Header1(0, Time1(0, 0), ""), 2, "/n", text, "", "", 0, [])
            writer.write(conn, bag_time, store.serialize_ros1(msg, "rosgraph_msgs/msg/Log"))
    assert [(e.time_ns, e.text) for e in ingest_bag(path).events] == [(100, "first"), (200, "second")]
