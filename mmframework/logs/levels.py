"""Log levels shared by ROS 1 (bit flags) and ROS 2 (Python logging values)."""

from __future__ import annotations

from typing import Final, Literal

Level = Literal["DEBUG", "INFO", "WARN", "ERROR", "FATAL"]

#: Levels from least to most severe.
LEVELS: Final[tuple[Level, ...]] = ("DEBUG", "INFO", "WARN", "ERROR", "FATAL")

ROS1_LEVELS: Final[dict[Level, int]] = {
    "DEBUG": 1,
    "INFO": 2,
    "WARN": 4,
    "ERROR": 8,
    "FATAL": 16,
}
ROS2_LEVELS: Final[dict[Level, int]] = {
    "DEBUG": 10,
    "INFO": 20,
    "WARN": 30,
    "ERROR": 40,
    "FATAL": 50,
}

_ALIASES: Final[dict[str, Level]] = {"WARNING": "WARN", "CRITICAL": "FATAL"}


def normalize_level(name: str) -> Level:
    """Return the canonical level for a name such as ``"info"`` or ``"WARNING"``.

    Args:
        name: Level name, case-insensitive; ``WARNING`` and ``CRITICAL`` are aliases.

    Returns:
        One of :data:`LEVELS`.

    Raises:
        ValueError: The name is not a known level.
    """
    upper = name.strip().upper()
    upper = _ALIASES.get(upper, upper)
    for level in LEVELS:
        if level == upper:
            return level
    msg = f"Unknown log level {name!r}; expected one of {', '.join(LEVELS)}."
    raise ValueError(msg)


def level_rank(level: str) -> int:
    """Return the severity rank of a level name (DEBUG=0 ... FATAL=4)."""
    return LEVELS.index(normalize_level(level))


def level_from_ros1(value: int) -> Level:
    """Map a ROS 1 ``rosgraph_msgs/Log`` level to a name.

    Non-standard values map to their most significant flag, so a malformed
    level degrades to the nearest known one instead of being dropped.
    """
    for level in reversed(LEVELS):
        if value >= ROS1_LEVELS[level]:
            return level
    return "DEBUG"


def level_from_ros2(value: int) -> Level:
    """Map a ROS 2 ``rcl_interfaces/Log`` level to a name.

    Values between the standard ones (as Python logging allows) round down;
    ``UNSET`` (0) counts as DEBUG.
    """
    for level in reversed(LEVELS):
        if value >= ROS2_LEVELS[level]:
            return level
    return "DEBUG"
