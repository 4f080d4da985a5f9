"""Log level names and their ROS 1 / ROS 2 numbers."""

from __future__ import annotations

import pytest

from mmframework.logs.levels import (
    LEVELS,
    ROS1_LEVELS,
    ROS2_LEVELS,
    level_from_ros1,
    level_from_ros2,
    level_rank,
    normalize_level,
)


def test_standard_numbers_round_trip() -> None:
    assert [ROS1_LEVELS[level] for level in LEVELS] == [1, 2, 4, 8, 16]
    assert [ROS2_LEVELS[level] for level in LEVELS] == [10, 20, 30, 40, 50]
    for level in LEVELS:
        assert level_from_ros1(ROS1_LEVELS[level]) == level
        assert level_from_ros2(ROS2_LEVELS[level]) == level


@pytest.mark.parametrize(("value", "expected"), [(0, "DEBUG"), (3, "INFO"), (12, "ERROR"), (255, "FATAL")])
def test_nonstandard_ros1_values_use_the_highest_flag(value: int, expected: str) -> None:
    assert level_from_ros1(value) == expected


@pytest.mark.parametrize(("value", "expected"), [(0, "DEBUG"), (25, "INFO"), (45, "ERROR"), (99, "FATAL")])
def test_nonstandard_ros2_values_round_down(value: int, expected: str) -> None:
    assert level_from_ros2(value) == expected


def test_names_are_normalized() -> None:
    assert normalize_level(" warning ") == "WARN"
    assert normalize_level("critical") == "FATAL"
    assert normalize_level("info") == "INFO"
    assert level_rank("DEBUG") < level_rank("info") < level_rank("Warn") < level_rank("error") < level_rank("FATAL")


def test_unknown_level_is_rejected() -> None:
    with pytest.raises(ValueError, match="Unknown log level 'LOUD'"):
        normalize_level("LOUD")
