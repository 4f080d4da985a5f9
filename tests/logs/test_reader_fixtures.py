"""ingest_bag on every real bag under shared/fixtures/bags (see its README.md)."""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

import pytest

from mmframework.logs.reader import ingest_bag

# Same path as the fixture_bags fixture in conftest.py; needed here at collection time.
FIXTURE_BAGS = Path(__file__).resolve().parents[2].parent / "shared" / "fixtures" / "bags"


class Expected(NamedTuple):
    format: str
    message_count: int
    event_count: int
    fallback: bool


_TALKER_MCAP = Expected("ros2-mcap", 20, 10, fallback=False)
_TALKER_SQLITE3 = Expected("ros2-sqlite3", 20, 10, fallback=True)  # placeholder definitions
_CDR_TEST = Expected("ros2-mcap", 7, 0, fallback=False)

EXPECTED: dict[str, Expected] = {
    "ros1/example.bag": Expected("ros1", 8647, 10, fallback=False),
    "ros1/no-messages.bag": Expected("ros1", 0, 0, fallback=False),
    "ros1/example-unsorted-chunks.bag": Expected("ros1", 3, 0, fallback=False),
    "ros1/embag_test_2.bag": Expected("ros1", 2, 0, fallback=False),
    "ros2/talker_mcap": _TALKER_MCAP,
    "ros2/talker_mcap/talker.mcap": _TALKER_MCAP,
    "ros2/talker_sqlite3": _TALKER_SQLITE3,
    "ros2/talker_sqlite3/talker.db3": _TALKER_SQLITE3,
    "ros2/cdr_test_mcap": _CDR_TEST,
    "ros2/cdr_test_mcap/cdr_test_0.mcap": _CDR_TEST,
}


def _discover() -> list[str]:
    """Every bag file and bag folder in the fixtures, so new fixtures get ingested too."""
    if not FIXTURE_BAGS.is_dir():
        return []
    found = {p.parent for p in FIXTURE_BAGS.rglob("metadata.yaml")}
    found |= {p for p in FIXTURE_BAGS.rglob("*") if p.is_file() and p.suffix in {".bag", ".mcap", ".db3"}}
    return sorted(p.relative_to(FIXTURE_BAGS).as_posix() for p in found)


BAGS = _discover()


@pytest.mark.parametrize("name", BAGS or [pytest.param("", marks=pytest.mark.skip(reason="no fixture bags"))])
def test_every_fixture_bag_ingests(fixture_bags: Path, name: str) -> None:
    result = ingest_bag(fixture_bags / name)
    assert result.message_count == sum(result.topic_counts.values())
    assert list(result.events) == sorted(result.events, key=lambda e: e.time_ns)
    assert set(result.topic_counts) == set(result.topics)
    if expected := EXPECTED.get(name):
        got = Expected(result.format, result.message_count, len(result.events), result.used_fallback_typestore)
        assert got == expected


def test_all_documented_fixtures_are_present(fixture_bags: Path) -> None:
    assert set(EXPECTED) <= set(BAGS)


def test_ros1_example_rosout(fixture_bags: Path) -> None:
    result = ingest_bag(fixture_bags / "ros1/example.bag")
    assert result.topics["/rosout"] == "rosgraph_msgs/msg/Log"
    assert result.topic_counts["/rosout"] == 10
    assert result.topic_counts["/turtle1/pose"] == 1344
    assert {e.level for e in result.events} == {"INFO"}
    assert {e.topic for e in result.events} == {"/rosout"}
    assert result.events[0].node == "/sim"
    assert result.events[0].text.startswith("Spawning turtle [turtle2]")
    assert result.events[-1].text == "Subscribing to /turtle1/pose"
    assert result.results == ()
    assert result.memory_update == {"buoys_found": [], "completed_missions": []}


def test_ros1_empty_bag(fixture_bags: Path) -> None:
    result = ingest_bag(fixture_bags / "ros1/no-messages.bag")
    assert (result.message_count, result.events, result.results) == (0, (), ())


def test_ros1_unsorted_chunks(fixture_bags: Path) -> None:
    result = ingest_bag(fixture_bags / "ros1/example-unsorted-chunks.bag")
    assert result.topics == {"foo": "std_msgs/msg/String"}
    assert result.topic_counts == {"foo": 3}


def test_ros1_std_msgs_string(fixture_bags: Path) -> None:
    result = ingest_bag(fixture_bags / "ros1/embag_test_2.bag")
    assert result.topics == {"chatter": "std_msgs/msg/String"}
    assert result.events == ()


@pytest.mark.parametrize("name", ["ros2/talker_mcap", "ros2/talker_mcap/talker.mcap", "ros2/talker_sqlite3"])
def test_ros2_talker_rosout(fixture_bags: Path, name: str) -> None:
    result = ingest_bag(fixture_bags / name)
    assert result.topics == {
        "/parameter_events": "rcl_interfaces/msg/ParameterEvent",
        "/rosout": "rcl_interfaces/msg/Log",
        "/topic": "std_msgs/msg/String",
    }
    assert result.topic_counts == {"/parameter_events": 0, "/rosout": 10, "/topic": 10}
    assert [e.text for e in result.events] == [f"Publishing: 'Hello, world! {i}'" for i in range(10)]
    assert {(e.level, e.node, e.topic) for e in result.events} == {("INFO", "minimal_publisher", "/rosout")}
    assert result.events[0].time_ns == 1_585_866_235_112_130_688


def test_ros2_folder_quirk_is_noted(fixture_bags: Path) -> None:
    # Read through metadata.yaml rosbags yields 0 messages (QoS mismatch); the storage file is read instead.
    result = ingest_bag(fixture_bags / "ros2/talker_mcap")
    assert result.notes == ("metadata.yaml yielded 0 of 20 messages; read talker.mcap directly",)
    assert ingest_bag(fixture_bags / "ros2/talker_mcap/talker.mcap").notes == ()


def test_ros2_sqlite3_needs_fallback(fixture_bags: Path) -> None:
    result = ingest_bag(fixture_bags / "ros2/talker_sqlite3/talker.db3")
    assert result.used_fallback_typestore is True
    assert any("rcl_interfaces/msg/Log" in note and "standard typestore" in note for note in result.notes)


def test_ros2_cdr_test_types_are_listed_not_decoded(fixture_bags: Path) -> None:
    result = ingest_bag(fixture_bags / "ros2/cdr_test_mcap")
    assert result.topics == {"/array_topic": "test_msgs/msg/Arrays", "/test_topic": "test_msgs/msg/BasicTypes"}
    assert result.topic_counts == {"/array_topic": 4, "/test_topic": 3}
