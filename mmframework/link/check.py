"""What `mmf validate` checks of a link beyond its own file: the message definitions and the vehicle spec.

Every field the link file or its table names must exist in the message (or action) it belongs to, with a
type its value fits: ids are integers, tags, states and reasons strings, memory sources lists. Every operation
the manager can plan must have a row in the table, and every memory field the link fills must exist in the
spec. Definitions are read with genmsg (``ros1.definitions``), never with rospy; without genmsg the message
checks are skipped and the caller says so. The first problem raises one ``LinkSpecError`` line naming the
link file (or its table), the line, the key path and a hint.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping
from dataclasses import dataclass
from typing import Any

from .errors import LinkSpecError
from .spec import ActionLinkFile, LinkSpec, TopicLinkFile, topic_problem

_INTS = {"int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "byte", "char"}
_FLOATS = {"float32", "float64"}


@dataclass(frozen=True)
class LinkReport:
    """What the link declares, for `mmf validate`'s ok line; ``notes`` are checks that could not run."""

    summary: str
    notes: tuple[str, ...] = ()


def _bits(kind: str) -> tuple[int, int]:
    if kind in ("byte", "int8"):
        return -(2**7), 2**7 - 1
    if kind in ("char", "uint8"):
        return 0, 2**8 - 1
    size = int(kind.removeprefix("u").removeprefix("int"))
    return (0, 2**size - 1) if kind.startswith("u") else (-(2 ** (size - 1)), 2 ** (size - 1) - 1)


def value_problem(kind: str, value: Any) -> str | None:
    """Why ``value`` (from YAML) does not fit the ROS field type ``kind``, or None."""
    if kind.endswith("]"):
        element = kind[: kind.index("[")]
        if not isinstance(value, list):
            return f"{kind} needs a list, got {type(value).__name__}"
        for item in value:
            if problem := value_problem(element, item):
                return problem
        return None
    if kind in _INTS:
        if isinstance(value, bool) or not isinstance(value, int):
            return f"{kind} needs an integer, got {value!r}"
        low, high = _bits(kind)
        return None if low <= value <= high else f"{value} is out of range for {kind} ({low}..{high})"
    if kind in _FLOATS:
        ok = isinstance(value, (int, float)) and not isinstance(value, bool)
        return None if ok else f"{kind} needs a number, got {value!r}"
    if kind == "bool":
        return None if isinstance(value, bool) else f"bool needs true or false, got {value!r}"
    if kind == "string":
        return None if isinstance(value, str) else f"string needs text, got {value!r} (quote it)"
    return f"a {kind} field cannot be filled from YAML"


class _Checker:
    def __init__(self, link: LinkSpec, memory_fields: Collection[str]) -> None:
        self.link = link
        self.memory_fields = memory_fields

    def definition(self, type_name: str, loc: tuple[str, ...]) -> dict[str, str]:
        from .ros1.definitions import load_definition

        try:
            return load_definition(type_name, self.link.message_dirs).fields
        except LinkSpecError as exc:
            hint = (
                "e.g. std_msgs/String or my_msgs/StartMission"
                if "package/Name" in exc.reason
                else "ship its .msg (or .action) under `messages` as package/Name.msg, or install its ROS package"
            )
            raise self.link.error(loc, exc.reason, hint) from None

    def field(
        self,
        fields: Mapping[str, str],
        type_name: str,
        name: str,
        loc: tuple[str, ...],
        want: str | None = None,
    ) -> str:
        """The type of field ``name``; ``want`` ``int``, ``string`` or ``list`` also checks it."""
        if name not in fields:
            known = ", ".join(f for f in fields if f != "header") or "none"
            raise self.link.error(loc, f"{type_name} has no field {name!r}", f"its fields: {known}")
        kind = fields[name]
        fits = {
            "int": kind in _INTS,
            "string": kind == "string",
            "list": kind.endswith("]"),
        }
        if want is not None and not fits[want]:
            words = {"int": "an integer", "string": "a string", "list": "a list (T[])"}
            raise self.link.error(
                loc, f"{type_name}.{name} is {kind}, not {words[want]}", f"this key needs {words[want]}"
            )
        return kind

    def values(
        self, fields: Mapping[str, str], type_name: str, values: Mapping[str, Any], loc: tuple[str, ...]
    ) -> None:
        for name, value in values.items():
            kind = self.field(fields, type_name, name, (*loc, name))
            if problem := value_problem(kind, value):
                raise self.link.error((*loc, name), problem, f"{type_name}.{name} is {kind}")

    def table(self, fields: Mapping[str, str], type_name: str, ignore: Collection[str], tag_field: str | None) -> None:
        for tag, row in self.link.table.items():
            for name, value in row.items():
                if name in ignore:
                    continue
                loc = ("missions", tag, name)
                if name not in fields:
                    known = ", ".join(f for f in fields if f != "header") or "none"
                    raise self.link.error(
                        loc,
                        f"{type_name} has no field {name!r}",
                        f"its fields: {known}; or list it in ignore_fields",
                        table=True,
                    )
                if name == tag_field:
                    raise self.link.error(
                        loc,
                        f"{name} is the tag field: the link writes the tag there",
                        "drop it from the row",
                        table=True,
                    )
                if problem := value_problem(fields[name], value):
                    raise self.link.error(loc, problem, f"{type_name}.{name} is {fields[name]}", table=True)

    def memory(
        self, fields: Mapping[str, str], type_name: str, memory: Mapping[str, str], loc: tuple[str, ...]
    ) -> None:
        for target, source in memory.items():
            if target not in self.memory_fields:
                known = ", ".join(self.memory_fields) or "none"
                raise self.link.error(
                    (*loc, target), f"the vehicle spec has no memory field {target!r}", f"memory fields: {known}"
                )
            self.field(fields, type_name, source, (*loc, target), "list")

    def topic(self, file: TopicLinkFile) -> str:
        start, status = file.start, file.status
        start_fields = self.definition(start.type, ("start", "type"))
        if start.id_field:
            self.field(start_fields, start.type, start.id_field, ("start", "id_field"), "int")
        if start.tag_field:
            self.field(start_fields, start.type, start.tag_field, ("start", "tag_field"), "string")
        self.values(start_fields, start.type, start.stop_fields, ("start", "stop_fields"))
        if start.cancel_fields:
            self.values(start_fields, start.type, start.cancel_fields, ("start", "cancel_fields"))
        if start.deadline_s is not None and start_fields.get("header") != "std_msgs/Header":
            raise self.link.error(
                ("start", "deadline_s"),
                f"{start.type} has no std_msgs/Header header: a start carries no stamp to be old by",
                "drop deadline_s, or use a start type with a header",
            )
        self.table(start_fields, start.type, start.ignore_fields, start.tag_field)
        status_fields = self.definition(status.type, ("status", "type"))
        for key, want in (("id_field", "int"), ("tag_field", "string"), ("state_field", "string")):
            if (name := getattr(status, key)) is not None:
                self.field(status_fields, status.type, name, ("status", key), want)
        for key in ("reason_field", "text_field"):
            if (name := getattr(status, key)) is not None:
                self.field(status_fields, status.type, name, ("status", key), "string")
        if status.echoes_field is not None:
            self.field(start_fields, start.type, status.echoes_field, ("status", "echoes_field"))
        if file.objects is not None:
            objects = self.definition(file.objects.type, ("objects", "type"))
            self.memory(objects, file.objects.type, file.objects.memory, ("objects", "memory"))
        if file.heartbeat is not None:
            self.definition(file.heartbeat.type, ("heartbeat", "type"))
        return f"topics: starts {start.type} on {start.topic}, statuses {status.type} on {status.topic}"

    def action(self, file: ActionLinkFile) -> str:
        action = file.action
        goal_type, result_type, feedback_type = (f"{action.type}{part}" for part in ("Goal", "Result", "Feedback"))
        goal = self.definition(goal_type, ("action", "type"))
        result = self.definition(result_type, ("action", "type"))
        feedback = self.definition(feedback_type, ("action", "type"))
        if action.tag_field:
            self.field(goal, goal_type, action.tag_field, ("action", "tag_field"), "string")
        self.table(goal, goal_type, action.ignore_fields, action.tag_field)
        if file.feedback.text_field:
            self.field(feedback, feedback_type, file.feedback.text_field, ("feedback", "text_field"), "string")
        self.memory(feedback, feedback_type, file.feedback.memory, ("feedback", "memory"))
        for key in ("reason_field", "state_field"):
            if (name := getattr(file.result, key)) is not None:
                self.field(result, result_type, name, ("result", key), "string")
        self.memory(result, result_type, file.result.memory, ("result", "memory"))
        if file.heartbeat is not None:
            self.definition(file.heartbeat.type, ("heartbeat", "type"))
        return f"actionlib: {action.type} goals on {action.name}"


def check_link(
    link: LinkSpec, operations: Collection[str], memory_fields: Collection[str], skip_tag: str
) -> LinkReport:
    """Check ``link`` against its message definitions and the vehicle spec's operations and memory.

    Args:
        link: the loaded link file.
        operations: the tags the manager can plan (the spec's and the plugins').
        memory_fields: the spec's memory field names.
        skip_tag: the manager's skip tag, which runs nothing and needs no row.

    Raises:
        LinkSpecError: the first problem, as one line with the file, line, key path and hint.
    """
    file = link.file
    for k, node in enumerate(file.log.nodes or []):
        if problem := topic_problem(node):
            raise link.error(("log", "nodes", str(k)), problem, "node names look like /vehicle_executive")
    reachable = set(link.table) | set(link.aliases)
    for tag in operations:
        if tag != skip_tag and tag not in reachable:
            raise link.error(
                ("missions",),
                f"operation {tag!r} of the vehicle spec has no row: the manager could plan it but not start it",
                f"add `{tag}: {{...}}` under missions (or an alias)",
                table=True,
            )
    from .ros1.definitions import genmsg_missing

    count = f"{len(link.table)} tags, {len(link.aliases)} aliases"
    if (missing := genmsg_missing()) is not None:
        kind = "topics" if isinstance(file, TopicLinkFile) else "actionlib"
        return LinkReport(f"{kind}, {count}", (f"message fields not checked: {missing}",))
    checker = _Checker(link, memory_fields)
    summary = checker.topic(file) if isinstance(file, TopicLinkFile) else checker.action(file)
    return LinkReport(f"{summary}; {count}")
