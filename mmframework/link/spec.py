"""The link file (``ros_link.yaml`` beside a vehicle spec): a vehicle's live mission interface, declared in YAML.

Two transports. ``ros1`` links are topics: which topic and message start a mission and which fields each tag
fills (a table such as zeno's ``missions.yaml``), how to read the status topic (fields, or a pattern over one
string field, and a table of state words), where the log lines and mission objects arrive, which topic proves
the vehicle is alive, and what the manager sends when it gives up on a start. ``ros1_action`` links are an
actionlib action server: the action's name and type, how a tag fills the goal, and how feedback and result map
to events, memory and states; stop and give-up are actionlib cancels. A vehicle that already has a ROS mission
interface is ported with this file and a vehicle spec, no Python.

Structure and the checks within one file live here (pydantic); ``check`` adds what needs the message
definitions and the vehicle spec (``mmf validate``).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, ValidationError, model_validator

from mmframework.errors import SpecError

from .errors import LinkSpecError

LINK_FILE = "ros_link.yaml"

LinkState = Literal["RUNNING", "SUCCESS", "FAILURE", "ABORTED"]
DEFAULT_STATES: dict[str, LinkState] = {
    "RUNNING": "RUNNING",
    "SUCCESS": "SUCCESS",
    "FAILURE": "FAILURE",
    "ABORTED": "ABORTED",
}
PATTERN_GROUPS = frozenset({"tag", "state", "id", "reason"})
_GRAPH_NAME = re.compile(r"^/?[A-Za-z][A-Za-z0-9_]*(/[A-Za-z][A-Za-z0-9_]*)*$")


def topic_problem(name: str) -> str | None:
    """Why ``name`` is no well-formed ROS graph name (topic, action or node), or None."""
    if not _GRAPH_NAME.match(name):
        return (
            f"{name!r} is no ROS name: segments of letters, digits and _ that start with a letter, "
            "separated by single '/', e.g. /auv/start"
        )
    return None


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _check_topic(value: str, where: str) -> None:
    if problem := topic_problem(value):
        raise SpecError(problem, field=where, hint="ROS topic and action names look like /vehicle/name")


class StartSection(_Strict):
    """The message that starts (and stops) a mission, and what the manager sends when it gives up on one."""

    topic: str = Field(description="Topic the manager publishes start messages on, e.g. /zeno/simm.")
    type: str = Field(
        description="Message type, package/Name, e.g. zeno_msgs/SetInfoMissionManager or std_msgs/String."
    )
    table: str = Field(
        description="YAML file (relative to the link file) whose `missions:` maps each tag to the message fields "
        "it fills, and whose optional `aliases:` maps a tag to the tags it stands for."
    )
    tag_field: str | None = Field(None, description="A string field that carries the tag itself, if any.")
    id_field: str | None = Field(
        None,
        description="Integer field the link fills with a fresh mission id per start. Without one, a start is matched "
        "to the next status that names its tag (docs/ros.md says what that cannot guarantee).",
    )
    ignore_fields: list[str] = Field(
        default_factory=list, description="Table keys that are not message fields (e.g. description)."
    )
    stop_fields: dict[str, Any] = Field(
        description="Fields of the stop message; a tag whose fields include all of them is a stop, not a mission."
    )
    cancel_fields: dict[str, Any] | None = Field(
        None,
        description="Fields of the cancel message, which the link sends with the id of the start to drop "
        "(`give_up: cancel`). The vehicle drops that start if it has not begun it, aborts it if it has, and "
        "answers with a final status for the id.",
    )
    give_up: Literal["cancel", "stop"] = Field(
        "stop",
        description="What the manager sends when a start does not begin within timeouts.start_s or the link is "
        "lost: `cancel` (the cancel message for that id; needs id_field and cancel_fields) or `stop` (the stop "
        "message, which aborts whatever runs).",
    )
    deadline_s: float | None = Field(
        None,
        gt=0,
        description="The vehicle side refuses a start whose header stamp is older than this when it would begin "
        "it (a FAILURE status for its id). Below timeouts.start_s, so a start the manager gave up on never begins "
        "even when the cancel is lost. Needs a `header` field in the start type.",
    )


class StatusSection(_Strict):
    """The status topic and how to read it: separate fields, or one string field parsed with a pattern."""

    topic: str = Field(description="Topic of the vehicle's mission status.")
    type: str = Field(description="Message type, e.g. mmf_msgs/MissionStatus or std_msgs/String.")
    id_field: str | None = Field(None, description="Integer field with the mission id the start message carried.")
    tag_field: str | None = Field(None, description="String field with the mission tag.")
    state_field: str | None = Field(None, description="String field with the state word (or use text_field).")
    reason_field: str | None = Field(None, description="String field with the reason of a failure or abort.")
    text_field: str | None = Field(
        None, description="A string field that holds the whole status, read with `pattern` (e.g. data)."
    )
    pattern: str | None = Field(
        None,
        description="Python regular expression the text_field must match whole, with named groups `state` "
        "(required), `tag`, `id` and `reason`, e.g. '(?P<tag>.+):(?P<state>[A-Z]+)'.",
    )
    states: dict[str, LinkState] = Field(
        default_factory=lambda: dict(DEFAULT_STATES),
        description="Each state word the vehicle sends (matched whole) to what it means: RUNNING, SUCCESS, FAILURE "
        "or ABORTED. A word not listed is ignored with a note.",
    )
    echoes_field: str | None = Field(
        None,
        description="The start field whose value a status names as its tag, when the vehicle calls missions its "
        "own way (e.g. `data`: the mission name the start sent); default: the tag itself.",
    )

    @model_validator(mode="after")
    def _readable(self) -> StatusSection:
        if self.pattern is None and self.text_field is None:
            if self.state_field is None:
                raise SpecError(
                    "give state_field, or text_field and pattern",
                    field="status",
                    hint="a status is read from fields (state_field, ...) or from one string field by a pattern",
                )
            return self
        if self.pattern is None or self.text_field is None:
            missing = "pattern" if self.pattern is None else "text_field"
            raise SpecError(
                f"{missing} is missing: text_field and pattern go together",
                field=f"status.{missing}",
                hint="the pattern reads the string field text_field names, e.g. text_field: data",
            )
        if self.state_field is not None:
            raise SpecError("state_field and pattern both say where the state is: keep one", field="status.state_field")
        try:
            groups = set(re.compile(self.pattern).groupindex)
        except re.error as exc:
            raise SpecError(
                f"pattern does not compile: {exc}", field="status.pattern", hint="a Python regular expression"
            ) from None
        if "state" not in groups:
            raise SpecError(
                "pattern has no (?P<state>...) group", field="status.pattern", hint="name the state word's group state"
            )
        if unknown := sorted(groups - PATTERN_GROUPS):
            raise SpecError(
                f"pattern group {', '.join(map(repr, unknown))} is none the link reads",
                field="status.pattern",
                hint=f"named groups: {', '.join(sorted(PATTERN_GROUPS))}",
            )
        return self

    def gives(self, what: Literal["id", "tag", "reason"]) -> bool:
        """Whether a status carries the mission's ``what`` (a field or a pattern group)."""
        if self.pattern is not None:
            return what in re.compile(self.pattern).groupindex
        return getattr(self, f"{what}_field") is not None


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

    link_lost_s: float = Field(3.0, gt=0, description="Heartbeat silence after which the link counts as lost.")
    start_s: float = Field(5.0, gt=0, description="Wait for a vehicle to subscribe and report RUNNING.")
    cancel_s: float = Field(
        2.0,
        gt=0,
        description="After giving up on a start, how long to wait for the vehicle's final status of it. Without "
        "one the outcome is UNKNOWN (the mission may still run) and the manager asks the operator.",
    )


class _LinkBase(_Strict):
    transport: str = Field(description="`ros1`: topics; `ros1_action`: an actionlib action server.")
    messages: str | None = Field(
        None, description="Folder of .msg and .action files (package/Name.msg), relative to the link file."
    )
    log: LogSection = Field(
        default_factory=LogSection, description="The vehicle's log lines: they become the mission's events."
    )
    heartbeat: HeartbeatSection | None = Field(
        None,
        description="A topic the vehicle always publishes. Without one: a topic link counts as lost when nothing "
        "subscribes to its start topic; an action link listens to the server's status topic (actionlib "
        "servers publish it at 5 Hz).",
    )
    timeouts: TimeoutsSection = Field(default_factory=TimeoutsSection, description="How long the manager waits.")


class TopicLinkFile(_LinkBase):
    """A link over topics (``transport: ros1``): start messages out, statuses, log lines and objects in."""

    transport: Literal["ros1"] = Field(description="`ros1`: topics; `ros1_action`: an actionlib action server.")
    start: StartSection = Field(description="The start message, its table, and the stop and cancel messages.")
    status: StatusSection = Field(description="The vehicle's mission statuses.")
    objects: ObjectsSection | None = Field(None, description="The mission objects that fill memory fields.")

    @model_validator(mode="after")
    def _consistent(self) -> TopicLinkFile:
        start, status = self.start, self.status
        for where, topic in (
            ("start.topic", start.topic),
            ("status.topic", status.topic),
            ("log.topic", self.log.topic),
        ):
            _check_topic(topic, where)
        if self.objects is not None:
            _check_topic(self.objects.topic, "objects.topic")
        if self.heartbeat is not None:
            _check_topic(self.heartbeat.topic, "heartbeat.topic")
        if not start.stop_fields:
            raise SpecError(
                "give at least one field of the stop message",
                field="start.stop_fields",
                hint="e.g. stop_fields: {mission_tag: 4}, or {data: abort} for a string topic",
            )
        if start.id_field is not None and not status.gives("id"):
            raise SpecError(
                "starts carry an id (start.id_field) but statuses do not",
                field="status",
                hint="give status.id_field (or an id group in the pattern), or drop start.id_field",
            )
        if start.id_field is None and status.gives("id"):
            raise SpecError(
                "statuses carry an id but starts do not", field="start.id_field", hint="name the start's id field"
            )
        if status.echoes_field is not None and not status.gives("tag"):
            raise SpecError(
                "echoes_field says which start field a status's tag names, and statuses carry no tag",
                field="status.echoes_field",
                hint="give status.tag_field or a tag group in the pattern",
            )
        if not status.gives("tag") and not status.gives("id"):
            raise SpecError(
                "a status names neither its mission's id nor its tag: nothing matches it to a start",
                field="status",
                hint="give status.tag_field, or a tag group in the pattern",
            )
        if start.give_up == "cancel":
            if start.id_field is None:
                raise SpecError(
                    "give_up: cancel drops a start by its id, and starts carry none",
                    field="start.give_up",
                    hint="give start.id_field, or give_up: stop",
                )
            if not start.cancel_fields:
                raise SpecError(
                    "give_up: cancel needs the cancel message's fields",
                    field="start.cancel_fields",
                    hint="e.g. cancel_fields: {mission_tag: 0}",
                )
        if start.cancel_fields and start.cancel_fields == start.stop_fields:
            raise SpecError(
                "the cancel message is the stop message",
                field="start.cancel_fields",
                hint="a cancel drops one start by id; give it fields of its own",
            )
        if start.deadline_s is not None and start.deadline_s >= self.timeouts.start_s:
            raise SpecError(
                f"deadline_s {start.deadline_s} is not below timeouts.start_s {self.timeouts.start_s}",
                field="start.deadline_s",
                hint="the vehicle must refuse a start before the manager gives up on it",
            )
        return self


class ActionSection(_Strict):
    """The actionlib action server that runs missions: one goal per tag."""

    name: str = Field(description="Action namespace, e.g. /auv/mission (topics /auv/mission/goal, .../cancel, ...).")
    type: str = Field(
        description="Action type package/Name: Name.action shipped under `messages`, or installed (NameAction, "
        "NameGoal, NameResult and NameFeedback derive from it)."
    )
    table: str = Field(
        description="YAML file (relative to the link file) whose `missions:` maps each tag to the goal fields it "
        "fills, and whose optional `aliases:` maps a tag to the tags it stands for."
    )
    tag_field: str | None = Field(None, description="A string goal field that carries the tag itself, if any.")
    ignore_fields: list[str] = Field(default_factory=list, description="Table keys that are not goal fields.")
    stop_tags: list[str] = Field(
        default_factory=list,
        description="Tags that stop the vehicle: they cancel the running goal instead of sending one.",
    )
    deadline_s: float | None = Field(
        None,
        gt=0,
        description="The server refuses (aborts) a goal whose goal_id stamp is older than this when it would begin "
        "it. Below timeouts.start_s.",
    )


class FeedbackSection(_Strict):
    """What an action's feedback adds to the mission."""

    text_field: str | None = Field(None, description="String feedback field: each feedback becomes a log event.")
    level: Literal["DEBUG", "INFO", "WARN", "ERROR"] = Field("INFO", description="Level of those events.")
    memory: dict[str, str] = Field(
        default_factory=dict, description="Memory field to the feedback field (a list) that fills it."
    )


class ResultSection(_Strict):
    """How an action's result maps to the task's state, reason and memory."""

    reason_field: str | None = Field(
        None, description="String result field with the reason; the goal status text is used without one."
    )
    state_field: str | None = Field(
        None,
        description="String result field with the vehicle's own verdict, read with `states`; without one the "
        "goal status decides (SUCCEEDED: SUCCESS; ABORTED, REJECTED: FAILURE; PREEMPTED, RECALLED: ABORTED).",
    )
    states: dict[str, LinkState] = Field(
        default_factory=lambda: dict(DEFAULT_STATES), description="State words of state_field to what they mean."
    )
    memory: dict[str, str] = Field(
        default_factory=dict, description="Memory field to the result field (a list) that fills it."
    )


class ActionLinkFile(_LinkBase):
    """A link to an actionlib action server (``transport: ros1_action``): goals, feedback, results, cancels."""

    transport: Literal["ros1_action"] = Field(description="`ros1`: topics; `ros1_action`: an actionlib action server.")
    action: ActionSection = Field(description="The action server, its type and the table of goals.")
    feedback: FeedbackSection = Field(default_factory=FeedbackSection, description="What feedback adds to a mission.")
    result: ResultSection = Field(default_factory=ResultSection, description="How a result ends a mission.")

    @model_validator(mode="after")
    def _consistent(self) -> ActionLinkFile:
        _check_topic(self.action.name, "action.name")
        _check_topic(self.log.topic, "log.topic")
        if self.heartbeat is not None:
            _check_topic(self.heartbeat.topic, "heartbeat.topic")
        deadline = self.action.deadline_s
        if deadline is not None and deadline >= self.timeouts.start_s:
            raise SpecError(
                f"deadline_s {deadline} is not below timeouts.start_s {self.timeouts.start_s}",
                field="action.deadline_s",
                hint="the server must refuse a goal before the manager gives up on it",
            )
        return self


LinkFile = Annotated[TopicLinkFile | ActionLinkFile, Field(discriminator="transport")]
_LINK_ADAPTER: TypeAdapter[TopicLinkFile | ActionLinkFile] = TypeAdapter(LinkFile)


@dataclass(frozen=True)
class LinkSpec:
    """A loaded link file with its table of tags.

    Attributes:
        path: the link file.
        file: its validated content.
        table: tag to the message (or goal) fields it fills.
        aliases: tag to the tags it stands for.
        lines: line of each key path of the link file (for later checks' errors).
        table_lines: the same for the table file.
    """

    path: Path
    file: TopicLinkFile | ActionLinkFile
    table: Mapping[str, Mapping[str, Any]]
    aliases: Mapping[str, tuple[str, ...]]
    lines: Mapping[tuple[str, ...], int] = field(default_factory=dict)
    table_lines: Mapping[tuple[str, ...], int] = field(default_factory=dict)

    @property
    def messages_dir(self) -> Path | None:
        """The folder of shipped .msg/.action files, if the link declares one."""
        return self.path.parent / self.file.messages if self.file.messages else None

    @property
    def message_dirs(self) -> tuple[Path, ...]:
        """``messages_dir`` as the search path the message loaders take."""
        return (self.messages_dir,) if self.messages_dir is not None else ()

    @property
    def table_path(self) -> Path:
        """The table file."""
        section = self.file.start if isinstance(self.file, TopicLinkFile) else self.file.action
        return self.path.parent / section.table

    def _section(self) -> StartSection | ActionSection:
        return self.file.start if isinstance(self.file, TopicLinkFile) else self.file.action

    def fields_of(self, tag: str) -> dict[str, Any]:
        """The start-message (or goal) fields ``tag`` fills (the tag itself in ``tag_field``; the id is the link's).

        Raises:
            LinkSpecError: the table has no such tag.
        """
        try:
            row = self.table[tag]
        except KeyError:
            msg = f"{self.path}: the link's table has no mission {tag!r} (known: {', '.join(self.table)})"
            raise LinkSpecError(msg) from None
        section = self._section()
        fields = {k: v for k, v in row.items() if k not in section.ignore_fields}
        if section.tag_field is not None:
            fields[section.tag_field] = tag
        return fields

    def is_stop(self, tag: str) -> bool:
        """Whether ``tag`` stops the vehicle (its fields are the stop message's, or it is an action stop tag)."""
        if isinstance(self.file, ActionLinkFile):
            return tag in self.file.action.stop_tags
        row = self.table.get(tag)
        return row is not None and all(row.get(k) == v for k, v in self.file.start.stop_fields.items())

    def expand(self, tags: list[str]) -> list[str]:
        """Aliases replaced by the tags they stand for."""
        return [t for tag in tags for t in self.aliases.get(tag, (tag,))]

    def error(
        self, loc: tuple[str, ...], message: str, hint: str | None = None, *, table: bool = False
    ) -> LinkSpecError:
        """A ``LinkSpecError`` naming this link file (or its table) and the line of ``loc``."""
        from mmframework.spec.positions import line_of

        path, lines = (self.table_path, self.table_lines) if table else (self.path, self.lines)
        return LinkSpecError(message, file=str(path), line=line_of(dict(lines), loc), field=".".join(loc), hint=hint)


REFERENCE = "docs/link-reference.md lists every key, its type and its default"


def _read(path: Path, what: str, hint: str) -> tuple[Any, dict[tuple[str, ...], int]]:
    from mmframework.spec.yaml_read import read_yaml

    if not path.is_file():
        raise LinkSpecError(f"cannot read the {what} (no such file)", file=str(path), hint=hint)
    try:
        return read_yaml(path)
    except SpecError as exc:
        hint = exc.hint or "check the YAML syntax at that line (quotes, brackets, indentation)"
        raise LinkSpecError(exc.reason, file=exc.file, line=exc.line, field=exc.field, hint=hint) from None


def _first_error(exc: ValidationError) -> tuple[tuple[str, ...], str, str | None]:
    error = exc.errors(include_url=False)[0]
    loc = tuple(str(p) for p in error["loc"])
    if loc and loc[0] in ("ros1", "ros1_action"):
        loc = loc[1:]  # the union's tag
    kind, msg, hint = error["type"], error["msg"], REFERENCE
    if kind == "extra_forbidden":
        msg, hint = f"unknown key {loc[-1]!r}", "check its spelling; docs/link-reference.md lists the keys"
    elif kind == "missing":
        msg = f"missing required key {loc[-1]!r}"
    elif kind in ("union_tag_not_found", "union_tag_invalid"):
        loc, hint = ("transport",), "ros1: topics; ros1_action: an actionlib server"
        got = error.get("input", {}).get("transport") if isinstance(error.get("input"), dict) else None
        msg = "missing required key 'transport'" if got is None else f"must be ros1 or ros1_action (got {got!r})"
    elif kind == "model_attributes_type" or kind == "dict_type":
        msg = f"expected a mapping, got {type(error.get('input')).__name__}"
    elif "input" in error and not isinstance(error["input"], (dict, list)):
        msg = f"{msg} (got {error['input']!r})"
    return loc, msg.replace("Value error, ", ""), hint


def load_link(path: Path) -> LinkSpec:
    """Load and validate a link file and its table.

    Raises:
        LinkSpecError: the file or its table does not load, or a field is wrong: one line naming the file, the
            line, the key path and a hint.
    """
    from mmframework.spec.positions import line_of

    raw, lines = _read(path, "link file", "pass --link FILE, or put ros_link.yaml beside the vehicle spec")
    where = str(path)
    if not isinstance(raw, dict):
        raise LinkSpecError(
            "the link file must be a mapping", file=where, line=1, hint="it starts `transport: ros1` or `ros1_action`"
        )
    try:
        file = _LINK_ADAPTER.validate_python(raw)
    except ValidationError as exc:
        loc, msg, hint = _first_error(exc)
        raise LinkSpecError(msg, file=where, line=line_of(lines, loc), field=".".join(loc) or None, hint=hint) from None
    except SpecError as exc:
        loc = tuple(exc.field.split(".")) if exc.field else ()
        hint = exc.hint or REFERENCE
        raise LinkSpecError(exc.reason, file=where, line=line_of(lines, loc), field=exc.field, hint=hint) from None
    section = file.start if isinstance(file, TopicLinkFile) else file.action
    table_path = path.parent / section.table
    table, table_lines = _read(table_path, "link's table", f"{section.table} is relative to {path.name}'s folder")
    missions = table.get("missions") if isinstance(table, dict) else None
    if not isinstance(missions, dict) or not missions:
        raise LinkSpecError(
            "the link's table needs a `missions:` mapping of tag to message fields",
            file=str(table_path),
            line=1,
            hint="missions: {go home: {kind: 1}}",
        )
    rows: dict[str, dict[str, Any]] = {}
    for tag, row in missions.items():
        if row is not None and not isinstance(row, dict):
            raise LinkSpecError(
                f"expected a mapping of message fields, got {type(row).__name__}",
                file=str(table_path),
                line=line_of(table_lines, ("missions", str(tag))),
                field=f"missions.{tag}",
                hint="{} when the tag fills no field",
            )
        rows[str(tag)] = dict(row or {})
    raw_aliases = table.get("aliases") or {}
    if not isinstance(raw_aliases, dict) or not all(isinstance(v, list) for v in raw_aliases.values()):
        raise LinkSpecError(
            "aliases must map a tag to a list of tags",
            hint="aliases: {survey and return: [survey area, return home]}",
            file=str(table_path),
            line=line_of(table_lines, ("aliases",)),
            field="aliases",
        )
    aliases = {str(tag): tuple(map(str, targets)) for tag, targets in raw_aliases.items()}
    for alias, targets in aliases.items():
        for k, target in enumerate(targets):
            if target not in rows:
                raise LinkSpecError(
                    f"alias {alias!r} stands for {target!r}, which has no row under missions",
                    file=str(table_path),
                    line=line_of(table_lines, ("aliases", alias, str(k))),
                    field=f"aliases.{alias}.{k}",
                    hint=f"missions: {', '.join(list(rows)[:6])}{', ...' if len(rows) > 6 else ''}",
                )
    if isinstance(file, ActionLinkFile):
        for k, tag in enumerate(file.action.stop_tags):
            if tag not in rows:
                raise LinkSpecError(
                    f"stop tag {tag!r} has no row in the table",
                    file=where,
                    line=line_of(lines, ("action", "stop_tags", str(k))),
                    field=f"action.stop_tags.{k}",
                    hint=f"add `{tag}: {{}}` under missions in {section.table}",
                )
    return LinkSpec(path, file, rows, aliases, lines, table_lines)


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
