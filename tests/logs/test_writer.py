"""BagWriter writes all three formats, and they ingest back into the same events."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest
from rosbags.highlevel import AnyReader

from mmframework.logs.errors import BagError
from mmframework.logs.mission_events import BagFormat, MissionEvent
from mmframework.logs.reader import ingest_bag
from mmframework.logs.writer import BagWriter

SEC = 1_000_000_000

TARGETS: list[tuple[BagFormat, str]] = [
    ("ros1", "mission.bag"),
    ("ros2-mcap", "mission_mcap"),
    ("ros2-sqlite3", "mission_sqlite3"),
    ("ros2-mcap", "mission.mcap"),
    ("ros2-sqlite3", "mission.db3"),
]


def _write_mission(bag: BagWriter) -> None:
    # Deliberately not in time order: ingestion must sort.
    bag.log(3 * SEC, "WARN", "/guidance", "Survey operations are underway.")
    bag.log(1 * SEC, "INFO", "/manager", "Mission 1 started.")
    bag.log(2 * SEC, "DEBUG", "/bt", "tick")
    bag.odometry(2 * SEC + 5, 1.0, -2.0, math.pi / 2, 0.3, 0.1, "map")
    bag.mission_status(4 * SEC, "make move red A", 1, "success", "", ["red"])
    bag.log(5 * SEC, "ERROR", "/manager", "Mission FAILED - target buoy NOT found")
    bag.log(6 * SEC + 7, "fatal", "/manager", "The mission failed.")
    bag.mission_status(6 * SEC, "make move black A", 2, "FAILURE", "target buoy NOT found", ["red", "white"])


@pytest.mark.parametrize(("fmt", "name"), TARGETS, ids=[name for _, name in TARGETS])
def test_round_trip(tmp_path: Path, fmt: BagFormat, name: str) -> None:
    target = tmp_path / name
    with BagWriter(target, format=fmt) as bag:
        _write_mission(bag)
    assert sorted(p.name for p in tmp_path.iterdir()) == [name], "temporary output left behind"
    if name.endswith((".mcap", ".db3", ".bag")):
        assert target.is_file()
    else:
        assert sorted(p.name for p in target.iterdir()) == sorted(
            ["metadata.yaml", f"{name}.{fmt[5:].replace('sqlite3', 'db3')}"]
        )

    result = ingest_bag(target)
    assert result.format == fmt
    assert result.path == str(target)
    assert result.message_count == 8
    assert result.used_fallback_typestore is False
    assert result.notes == ()
    log_type = "rosgraph_msgs/msg/Log" if fmt == "ros1" else "rcl_interfaces/msg/Log"
    assert result.topics == {
        "/mission_status": "mmf_msgs/msg/MissionStatus",
        "/odom": "nav_msgs/msg/Odometry",
        "/rosout": log_type,
    }
    assert result.topic_counts == {"/mission_status": 2, "/odom": 1, "/rosout": 5}
    assert result.events == (
        MissionEvent(1 * SEC, "INFO", "/manager", "Mission 1 started.", "/rosout"),
        MissionEvent(2 * SEC, "DEBUG", "/bt", "tick", "/rosout"),
        MissionEvent(3 * SEC, "WARN", "/guidance", "Survey operations are underway.", "/rosout"),
        MissionEvent(5 * SEC, "ERROR", "/manager", "Mission FAILED - target buoy NOT found", "/rosout"),
        MissionEvent(6 * SEC + 7, "FATAL", "/manager", "The mission failed.", "/rosout"),
    )
    assert [(r.mission, r.status, r.time_ns, r.reason, r.mission_id, r.buoys_found) for r in result.results] == [
        ("make move red A", "SUCCESS", 4 * SEC, "", 1, ("red",)),
        ("make move black A", "FAILURE", 6 * SEC, "target buoy NOT found", 2, ("red", "white")),
    ]
    assert result.memory_update == {"buoys_found": ["red", "white"], "completed_missions": ["make move red A"]}


@pytest.mark.parametrize(("fmt", "name"), TARGETS[:3], ids=[name for _, name in TARGETS[:3]])
def test_odometry_fields(tmp_path: Path, fmt: BagFormat, name: str) -> None:
    target = tmp_path / name
    with BagWriter(target, format=fmt) as bag:
        bag.odometry(7 * SEC + 1, 1.5, -2.0, math.pi / 2, 0.3, 0.1, "map", z=-4.0, yaw_rate=0.05)
    with AnyReader([target]) as reader:
        [(connection, timestamp, raw)] = list(reader.messages())
        odom: Any = reader.deserialize(raw, connection.msgtype)
    assert (connection.topic, timestamp) == ("/odom", 7 * SEC + 1)
    assert (odom.header.stamp.sec, odom.header.stamp.nanosec, odom.header.frame_id) == (7, 1, "map")
    assert odom.child_frame_id == "base_link"
    position, orientation = odom.pose.pose.position, odom.pose.pose.orientation
    assert (position.x, position.y, position.z) == (1.5, -2.0, -4.0)
    yaw = 2 * math.atan2(orientation.z, orientation.w)
    assert (orientation.x, orientation.y) == (0.0, 0.0)
    assert yaw == pytest.approx(math.pi / 2)
    linear, angular = odom.twist.twist.linear, odom.twist.twist.angular
    assert (linear.x, linear.y, angular.z) == (0.3, 0.1, 0.05)


@pytest.mark.parametrize(("fmt", "name"), TARGETS, ids=[name for _, name in TARGETS])
def test_failure_inside_block_leaves_nothing(tmp_path: Path, fmt: BagFormat, name: str) -> None:
    target = tmp_path / "out" / name
    with pytest.raises(RuntimeError, match="simulator crashed"), BagWriter(target, format=fmt) as bag:
        bag.log(1, "INFO", "/n", "started")
        raise RuntimeError("simulator crashed")
    assert not target.exists()
    assert list(target.parent.iterdir()) == []


@pytest.mark.parametrize(("fmt", "name"), TARGETS, ids=[name for _, name in TARGETS])
def test_empty_bag_is_valid(tmp_path: Path, fmt: BagFormat, name: str) -> None:
    with BagWriter(tmp_path / name, format=fmt):
        pass
    result = ingest_bag(tmp_path / name)
    assert (result.format, result.message_count, result.events, result.results) == (fmt, 0, (), ())
    assert result.memory_update == {"buoys_found": [], "completed_missions": []}


def test_abort_without_context_manager(tmp_path: Path) -> None:
    bag = BagWriter(tmp_path / "a.bag", format="ros1")
    bag.open()
    bag.log(1, "INFO", "/n", "x")
    bag.abort()
    assert list(tmp_path.iterdir()) == []
    with pytest.raises(BagError, match=r"not open: .*a\.bag"):
        bag.log(2, "INFO", "/n", "y")


def test_close_returns_final_path_and_rejects_reuse(tmp_path: Path) -> None:
    bag = BagWriter(tmp_path / "a", format="ros2-mcap")
    bag.open()
    assert bag.close() == tmp_path / "a"
    with pytest.raises(BagError, match="not open"):
        bag.close()
    with pytest.raises(BagError, match="Refusing to overwrite"):
        bag.open()


def test_double_open_is_rejected(tmp_path: Path) -> None:
    with BagWriter(tmp_path / "a.bag", format="ros1") as bag, pytest.raises(BagError, match="already open"):
        bag.open()


def test_existing_target_is_not_overwritten(tmp_path: Path) -> None:
    (tmp_path / "a.bag").write_text("keep me")
    with pytest.raises(BagError, match=r"Refusing to overwrite existing bag: .*a\.bag"):
        BagWriter(tmp_path / "a.bag", format="ros1")
    assert (tmp_path / "a.bag").read_text() == "keep me"


def test_target_created_meanwhile_is_not_overwritten(tmp_path: Path) -> None:
    target = tmp_path / "a.bag"
    with pytest.raises(BagError, match="Refusing to overwrite"), BagWriter(target, format="ros1") as bag:
        bag.log(1, "INFO", "/n", "x")
        target.write_text("someone else")
    assert target.read_text() == "someone else"
    assert [p.name for p in tmp_path.iterdir()] == ["a.bag"]


@pytest.mark.parametrize(
    ("name", "fmt", "match"),
    [
        ("a.mcap", "ros1", r"ROS 1 bag path must end in \.bag: .*a\.mcap"),
        ("a", "ros1", "ROS 1 bag path must end in .bag"),
        ("a.bag", "ros2-mcap", "Suffix '.bag' does not match format ros2-mcap"),
        ("a.db3", "ros2-mcap", "Suffix '.db3' does not match format ros2-mcap"),
        ("a.mcap", "ros2-sqlite3", "Suffix '.mcap' does not match format ros2-sqlite3"),
        ("a", "ros3", "Unknown bag format 'ros3'"),
    ],
)
def test_bad_target_is_rejected(tmp_path: Path, name: str, fmt: Any, match: str) -> None:
    with pytest.raises(BagError, match=match):
        BagWriter(tmp_path / name, format=fmt)


def test_bad_arguments_are_rejected(tmp_path: Path) -> None:
    with BagWriter(tmp_path / "a.bag", format="ros1") as bag:
        with pytest.raises(ValueError, match="Unknown log level 'LOUD'"):
            bag.log(1, "LOUD", "/n", "x")
        with pytest.raises(ValueError, match="Negative timestamp"):
            bag.log(-1, "INFO", "/n", "x")
    assert ingest_bag(tmp_path / "a.bag").message_count == 0


def test_unwritable_parent_is_a_bag_error(tmp_path: Path) -> None:
    (tmp_path / "file").write_text("not a folder")
    with pytest.raises(BagError, match=r"Cannot create bag .*file/a\.bag"):
        BagWriter(tmp_path / "file" / "a.bag", format="ros1").open()
