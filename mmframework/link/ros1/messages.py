"""ROS 1 message classes by type name: installed message packages, else generated from shipped definitions.

Generation uses genpy at run time (what ``rosbag`` does for the definitions it reads) on the full text genmsg
writes (``definitions``), so a vehicle's own message and action types need no catkin build: their ``.msg``
and ``.action`` files ship beside the link file as ``package/Name.msg``.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path
from typing import Any

from .definitions import check_type_name, is_installed, load_definition, shipped


@cache
def message_class(type_name: str, msg_dirs: tuple[Path, ...] = ()) -> Any:
    """The genpy message class of ``type_name`` (``package/Name``); a shipped definition wins over an installed one.

    Raises:
        LinkSpecError: the name is malformed or the type is neither installed nor shipped.
    """
    check_type_name(type_name)
    if not shipped(type_name, msg_dirs) and is_installed(type_name):
        import importlib

        package, name = type_name.split("/")
        return getattr(importlib.import_module(f"{package}.msg"), name)
    from genpy.dynamic import generate_dynamic

    generated = generate_dynamic(type_name, load_definition(type_name, msg_dirs).full_text)
    return generated[type_name]
