"""ROS 1 message classes by type name: from installed message packages, else generated from shipped .msg files.

Generation uses genpy at run time (what ``rosbag`` does for the definitions it reads), so a vehicle's own
message types need no catkin build: their ``.msg`` files ship beside the link file as ``package/Name.msg``.
"""

from __future__ import annotations

import importlib
from functools import cache
from importlib.resources import files
from pathlib import Path
from typing import Any

from mmframework.link.errors import LinkSpecError

_BUILTIN = frozenset(
    [
        "bool",
        "byte",
        "char",
        "int8",
        "uint8",
        "int16",
        "uint16",
        "int32",
        "uint32",
        "int64",
        "uint64",
        "float32",
        "float64",
        "string",
        "time",
        "duration",
    ]
)
_SEP = "=" * 80


def _framework_msg_dirs() -> list[Path]:
    root = files("mmframework")
    return [Path(str(root / "link" / "msg"))]


def _msg_file(type_name: str, dirs: tuple[Path, ...]) -> Path | None:
    package, name = type_name.split("/")
    for folder in dirs:
        candidate = folder / package / f"{name}.msg"
        if candidate.is_file():
            return candidate
    if type_name == "mmf_msgs/MissionStatus":  # shipped once, for the bag layer too
        return Path(str(files("mmframework.logs") / "msg" / "MissionStatus.msg"))
    return None


def _installed(type_name: str) -> Any | None:
    package, name = type_name.split("/")
    try:
        module = importlib.import_module(f"{package}.msg")
    except ImportError:
        return None
    return getattr(module, name, None)


def _dependencies(text: str, package: str) -> list[str]:
    deps: list[str] = []
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line or "=" in line.split()[-1] or len(line.split()) < 2:
            continue
        if "=" in line:  # a constant
            continue
        base = line.split()[0].split("[", 1)[0]
        if base in _BUILTIN:
            continue
        full = "std_msgs/Header" if base == "Header" else base if "/" in base else f"{package}/{base}"
        if full not in deps:
            deps.append(full)
    return deps


def _full_text(type_name: str, dirs: tuple[Path, ...], seen: set[str]) -> str:
    """The definition of ``type_name`` followed by its dependencies, in the form genpy and rosbag use."""
    path = _msg_file(type_name, dirs)
    if path is None:
        installed = _installed(type_name)
        if installed is None:
            msg = f"message type {type_name!r}: no installed package has it and no {type_name}.msg is shipped"
            raise LinkSpecError(msg)
        return str(installed._full_text)
    text = path.read_text(encoding="utf-8")
    blocks = [text.rstrip("\n")]
    for dep in _dependencies(text, type_name.split("/")[0]):
        if dep in seen:
            continue
        seen.add(dep)
        dep_text = _full_text(dep, dirs, seen)
        blocks.append(f"{_SEP}\nMSG: {dep}\n{dep_text.rstrip()}")
    return "\n".join(blocks) + "\n"


@cache
def message_class(type_name: str, msg_dirs: tuple[Path, ...] = ()) -> Any:
    """The genpy message class of ``type_name`` (``package/Name``).

    Raises:
        LinkSpecError: the name is malformed or the type is neither installed nor shipped.
    """
    if type_name.count("/") != 1:
        msg = f"message type {type_name!r}: write it as package/Name, e.g. std_msgs/String"
        raise LinkSpecError(msg)
    dirs = (*msg_dirs, *_framework_msg_dirs())
    if _msg_file(type_name, dirs) is None:
        installed = _installed(type_name)
        if installed is not None:
            return installed
    from genpy.dynamic import generate_dynamic

    generated = generate_dynamic(type_name, _full_text(type_name, dirs, {type_name}))
    return generated[type_name]
