"""The link file (``ros_link.yaml`` beside a vehicle spec): a vehicle's live mission interface, declared in YAML.

It says which topic and message start a mission and which fields each tag fills (a table such as zeno's
``missions.yaml``), how to read the status topic (id, tag, state, reason), where the log lines and the mission
objects arrive, which topic proves the vehicle is alive, and the timeouts. A vehicle that already has a ROS
mission interface is ported with this file and a vehicle spec, no Python.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from .errors import LinkSpecError

LINK_FILE = "ros_link.yaml"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class StartSection(_Strict):
    """The message that starts (and stops) a mission."""

    topic: str = Field(description="Topic the manager publishes start messages on, e.g. /zeno/simm.")
    type: str = Field(description="Message type, package/Name, e.g. zeno_msgs/SetInfoMissionManager.")
    table: str = Field(
        description="YAML file (relative to the link file) whose `missions:` maps each tag to the message fields "
        "it fills, and whose optional `aliases:` maps a tag to the tags it stands for."
    )
    tag_field: str | None = Field(None, description="A string field that carries the tag itself, if any.")
    id_field: str = Field(description="Integer field the link fills with a fresh mission id per start.")
    ignore_fields: list[str] = Field(
        default_factory=list, description="Table keys that are not message fields (e.g. description)."
    )
    stop_fields: dict[str, Any] = Field(
        description="Fields of the stop message; a tag whose fields include all of them is a stop, not a mission."
    )


class StatusSection(_Strict):
    """The status topic and how to read it."""

    topic: str = Field(description="Topic of the vehicle's mission status.")
    type: str = Field(description="Message type, e.g. mmf_msgs/MissionStatus.")
    id_field: str = Field(description="Field with the mission id the start message carried.")
    tag_field: str | None = Field(None, description="Field with the mission tag, for the log.")
    state_field: str = Field(description="Field with the state string.")
    reason_field: str | None = Field(None, description="Field with the reason of a failure or abort.")
    running: list[str] = Field(default_factory=lambda: ["RUNNING"], description="States that mean started.")
    success: list[str] = Field(default_factory=lambda: ["SUCCESS"], description="States that mean succeeded.")
    failure: list[str] = Field(default_factory=lambda: ["FAILURE"], description="States that mean failed.")
    aborted: list[str] = Field(default_factory=lambda: ["ABORTED"], description="States that mean aborted.")


class LogSection(_Strict):
    """Where the vehicle's log lines arrive (rosgraph_msgs/Log)."""

    topic: str = Field("/rosout", description="Log topic.")
    nodes: list[str] | None = Field(None, description="Only lines of these node names count; None: every node.")


class ObjectsSection(_Strict):
    """The mission objects topic and the memory fields it fills."""

    topic: str = Field(description="Topic of the mission objects.")
    type: str = Field(description="Message type, e.g. mmf_msgs/MissionObjects.")
    memory: dict[str, str] = Field(description="Memory field to the message field (a list) that fills it.")


class HeartbeatSection(_Strict):
    """A topic the vehicle publishes all the time: silence on it means the link is lost."""

    topic: str = Field(description="Topic, e.g. /odom.")
    type: str = Field(description="Message type, e.g. nav_msgs/Odometry.")


class TimeoutsSection(_Strict):
    """How long the manager waits before it concludes something went wrong."""

    link_lost_s: float = Field(3.0, gt=0, description="Heartbeat silence after which a running mission fails.")
    start_s: float = Field(5.0, gt=0, description="Wait for a vehicle to subscribe and report RUNNING.")


class LinkFile(_Strict):
    """The whole link file."""

    transport: Literal["ros1"] = Field(description="The transport; ros1 today (ros2 can be added beside it).")
    messages: str | None = Field(None, description="Folder of .msg files (package/Name.msg), relative to the file.")
    start: StartSection
    status: StatusSection
    log: LogSection = Field(default_factory=LogSection)
    objects: ObjectsSection | None = None
    heartbeat: HeartbeatSection
    timeouts: TimeoutsSection = Field(default_factory=TimeoutsSection)

    @model_validator(mode="after")
    def _stop_is_declared(self) -> LinkFile:
        if not self.start.stop_fields:
            msg = "start.stop_fields: give at least one field of the stop message"
            raise ValueError(msg)
        return self


@dataclass(frozen=True)
class LinkSpec:
    """A loaded link file with its table of tags.

    Attributes:
        path: the link file.
        file: its validated content.
        table: tag to the message fields it fills.
        aliases: tag to the tags it stands for.
    """

    path: Path
    file: LinkFile
    table: Mapping[str, Mapping[str, Any]]
    aliases: Mapping[str, tuple[str, ...]]

    @property
    def messages_dir(self) -> Path | None:
        """The folder of shipped .msg files, if the link declares one."""
        return self.path.parent / self.file.messages if self.file.messages else None

    def fields_of(self, tag: str) -> dict[str, Any]:
        """The start-message fields ``tag`` fills (the tag itself in ``tag_field``; the id is the link's).

        Raises:
            LinkSpecError: the table has no such tag.
        """
        try:
            row = self.table[tag]
        except KeyError:
            msg = f"{self.path}: the link's table has no mission {tag!r} (known: {', '.join(self.table)})"
            raise LinkSpecError(msg) from None
        start = self.file.start
        fields = {k: v for k, v in row.items() if k not in start.ignore_fields}
        if start.tag_field is not None:
            fields[start.tag_field] = tag
        return fields

    def is_stop(self, tag: str) -> bool:
        """Whether ``tag``'s fields are the stop message's."""
        row = self.table.get(tag)
        return row is not None and all(row.get(k) == v for k, v in self.file.start.stop_fields.items())

    def expand(self, tags: list[str]) -> list[str]:
        """Aliases replaced by the tags they stand for."""
        return [t for tag in tags for t in self.aliases.get(tag, (tag,))]


def _read_yaml(path: Path) -> Any:
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        msg = f"{path}: cannot read the link file ({exc.strerror})"
        raise LinkSpecError(msg) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"{path}:{mark.line + 1}" if mark is not None else str(path)
        msg = f"{where}: not valid YAML ({getattr(exc, 'problem', exc)})"
        raise LinkSpecError(msg) from None


def load_link(path: Path) -> LinkSpec:
    """Load and validate a link file and its table.

    Raises:
        LinkSpecError: the file or its table does not load, or a field is wrong (named with its path).
    """
    raw = _read_yaml(path)
    try:
        file = LinkFile.model_validate(raw)
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first["loc"]) or "(top)"
        msg = f"{path}: {where}: {first['msg']}"
        raise LinkSpecError(msg) from None
    table_path = path.parent / file.start.table
    table = _read_yaml(table_path)
    if not isinstance(table, dict) or not isinstance(table.get("missions"), dict):
        msg = f"{table_path}: the link's table needs a `missions:` mapping of tag to message fields"
        raise LinkSpecError(msg)
    missions = {str(tag): dict(row or {}) for tag, row in table["missions"].items()}
    aliases = {str(tag): tuple(map(str, targets)) for tag, targets in (table.get("aliases") or {}).items()}
    return LinkSpec(path, file, missions, aliases)


def link_path_for(spec_path: Path, given: Path | None = None) -> Path:
    """The link file: ``given``, else ``ros_link.yaml`` beside the vehicle spec.

    Raises:
        LinkSpecError: there is none.
    """
    path = given if given is not None else spec_path.parent / LINK_FILE
    if not path.is_file():
        msg = f"{path}: no link file; a live vehicle needs one beside its spec (see docs/ros.md) or --link FILE"
        raise LinkSpecError(msg)
    return path
