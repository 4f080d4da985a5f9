"""The custom ``mmf_msgs/msg/MissionStatus`` message and typestores that know it."""

from __future__ import annotations

from functools import cache
from importlib.resources import files
from typing import TYPE_CHECKING, Literal

from rosbags.typesys import Stores, get_types_from_msg, get_typestore

if TYPE_CHECKING:
    from rosbags.interfaces.typing import Typesdict
    from rosbags.typesys.store import Typestore

MISSION_STATUS_TYPE = "mmf_msgs/msg/MissionStatus"
MISSION_STATUS_TOPIC = "/mission_status"

RosVersion = Literal[1, 2]


@cache
def mission_status_msgdef() -> str:
    """Return the text of the shipped ``MissionStatus.msg``."""
    return files("mmframework.logs").joinpath("msg", "MissionStatus.msg").read_text("utf-8")


def mission_status_types() -> Typesdict:
    """Return the parsed ``MissionStatus`` definition, ready for ``Typestore.register``."""
    return get_types_from_msg(mission_status_msgdef(), MISSION_STATUS_TYPE)


def register_mission_status(typestore: Typestore) -> None:
    """Add ``mmf_msgs/msg/MissionStatus`` to ``typestore`` (no-op if already there)."""
    if MISSION_STATUS_TYPE not in typestore.types:
        typestore.register(mission_status_types())


def standard_typestore(ros_version: RosVersion) -> Typestore:
    """Return a fresh ROS 1 Noetic or ROS 2 Humble typestore with ``MissionStatus``.

    A new store each call: typestores are mutable and readers register bag types.
    """
    store = get_typestore(Stores.ROS1_NOETIC if ros_version == 1 else Stores.ROS2_HUMBLE)
    register_mission_status(store)
    return store
