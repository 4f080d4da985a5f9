"""Subtrees a spec gives as BehaviorTree.CPP v4 XML, read into the spec's node data before validation.

``behavior_trees: {gate: {btcpp: trees/gate.xml, id: Gate}}`` takes the ``<BehaviorTree ID="Gate">`` of that
file (beside the spec, confined to its folder as templates are) and turns it into the same node data a YAML
subtree has, so the parsed spec, ``mmf tree`` and the executor cannot tell the two apart. Positions are
recorded per XML element, so a later error in an imported node (an unknown behaviour, a bad parameter, a
subtree cycle) names the XML file and line. The mapping between the spec's node types and BT.CPP's nodes
is defined here once; ``mmframework.btcpp`` writes the same table the other way (docs/btcpp.md).
"""

from __future__ import annotations

import functools
import json
import math
import re
import xml.parsers.expat
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from mmframework.errors import SpecError, quote

from .data_files import SourceMap
from .paths import contained_file
from .yaml_guard import read_spec_text

BTCPP_FORMAT = "4"
FILE_KEY = "btcpp"
ID_KEY = "id"
MAX_XML_BYTES = 4 * 1024 * 1024
"""Largest BT.CPP file read (an exported Zeno file is about 20 kB)."""
MAX_XML_DEPTH = 200

# Spec composite (type, memory) <-> BT.CPP control node.
COMPOSITES: dict[tuple[str, bool], str] = {
    ("sequence", True): "Sequence",
    ("sequence", False): "ReactiveSequence",
    ("selector", True): "Fallback",
    ("selector", False): "ReactiveFallback",
}
PARALLEL = "Parallel"
# Spec parallel policy <-> BT.CPP Parallel's (success_count, failure_count); -1 is "all children".
PARALLEL_COUNTS: dict[str, tuple[int, int]] = {"success_on_all": (-1, 1), "success_on_one": (1, 1)}
# Spec decorator type <-> BT.CPP decorator.
DECORATORS: dict[str, str] = {
    "retry": "RetryUntilSuccessful",
    "repeat": "Repeat",
    "timeout": "Timeout",
    "inverter": "Inverter",
    "success_is_failure": "ForceFailure",
    "failure_is_success": "ForceSuccess",
    "running_is_failure": "RunningIsFailure",
    "one_shot": "OneShot",
}
# The one port of a decorator that takes one: spec type -> (BT.CPP port, spec field).
DECORATOR_PORTS: dict[str, tuple[str, str]] = {
    "retry": ("num_attempts", "attempts"),
    "repeat": ("num_cycles", "attempts"),
    "timeout": ("msec", "duration"),
}
CUSTOM_DECORATORS: dict[str, str] = {
    "RunningIsFailure": "py_trees' RunningIsFailure: a child still RUNNING is halted and the decorator fails.",
    "OneShot": "py_trees' OneShot: once the child succeeded, SUCCESS without ticking it again (for the mission).",
}
"""Decorators of the spec with no BT.CPP built-in: exported as custom nodes declared in the TreeNodesModel."""

BTCPP_BUILTINS = frozenset(
    {
        "Fallback",
        "AsyncFallback",
        "Sequence",
        "AsyncSequence",
        "SequenceWithMemory",
        "SequenceStar",
        "Parallel",
        "ParallelAll",
        "ReactiveSequence",
        "ReactiveFallback",
        "IfThenElse",
        "WhileDoElse",
        "Inverter",
        "RetryUntilSuccessful",
        "KeepRunningUntilFailure",
        "Repeat",
        "Timeout",
        "Delay",
        "RunOnce",
        "ForceSuccess",
        "ForceFailure",
        "AlwaysSuccess",
        "AlwaysFailure",
        "Script",
        "ScriptCondition",
        "SetBlackboard",
        "Sleep",
        "UnsetBlackboard",
        "SubTree",
        "Precondition",
        "Switch2",
        "Switch3",
        "Switch4",
        "Switch5",
        "Switch6",
        "LoopInt",
        "LoopBool",
        "LoopDouble",
        "LoopString",
        "WasEntryUpdated",
        "SkipUnlessUpdated",
        "WaitValueUpdate",
    }
)
"""BehaviorTree.CPP 4.8's built-in node IDs (BehaviorTreeFactory's constructor)."""

_SUPPORTED = sorted({*COMPOSITES.values(), PARALLEL, *DECORATORS.values(), "SubTree"})
_GENERIC_TAGS = frozenset({"Action", "Condition", "Decorator", "Control"})
_PORT_TAGS = {"input_port": "input", "output_port": "output", "inout_port": "inout"}
_MODEL_KINDS = frozenset({"Action", "Condition", "Decorator", "Control", "SubTree"})

# How a leaf parameter is written as an XML attribute; the port's `type` in the TreeNodesModel says which.
STRING_TYPE = "std::string"
JSON_TYPE = "json"
JSON_PREFIX = "json:"
_INT = re.compile(r"[+-]?\d+")
_FLOAT = re.compile(r"[+-]?(\d+\.?\d*([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?)")


def encode_value(value: Any, port_type: str) -> str:
    """The attribute text of a leaf parameter, read back by ``decode_value`` with the same port type.

    Raises:
        ValueError: a value XML cannot carry (a non-finite float, or JSON that does not encode).
    """
    if port_type == STRING_TYPE and isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            msg = f"{value!r} has no BT.CPP form"
            raise ValueError(msg)
        return repr(value)
    if isinstance(value, str) and not _ambiguous(value):
        return value
    try:
        return JSON_PREFIX + json.dumps(value, allow_nan=False, separators=(",", ":"))
    except (TypeError, ValueError) as exc:
        msg = f"{quote(value)} does not encode as JSON: {exc}"
        raise ValueError(msg) from None


def _ambiguous(text: str) -> bool:
    """A string that would read back as another type without a std::string port."""
    return text in {"true", "false"} or bool(_FLOAT.fullmatch(text)) or text.startswith(JSON_PREFIX)


def decode_value(text: str, port_type: str | None) -> Any:
    """A leaf parameter from its attribute text: by the port's declared type, else by its look.

    Raises:
        ValueError: text that does not fit the declared type, or bad JSON after ``json:``.
    """
    if port_type == STRING_TYPE:
        return text
    if text.startswith(JSON_PREFIX):
        try:
            return json.loads(text[len(JSON_PREFIX) :])
        except json.JSONDecodeError as exc:
            msg = f"bad JSON after 'json:': {exc.msg}"
            raise ValueError(msg) from None
    if port_type == "bool" or (port_type is None and text in {"true", "false"}):
        if text not in {"true", "false"}:
            msg = f"{quote(text)} is not true or false"
            raise ValueError(msg)
        return text == "true"
    numeric = port_type in {"int", "double", "float"}
    if _INT.fullmatch(text) and (numeric or port_type is None):
        return int(text)
    if _FLOAT.fullmatch(text) and (port_type in {"double", "float"} or port_type is None):
        return float(text)
    if numeric:
        msg = f"{quote(text)} is not a number ({port_type})"
        raise ValueError(msg)
    return text


# --------------------------------------------------------------------------- reading XML


@dataclass
class XmlElement:
    """One element of a BT.CPP file: its tag, attributes in order, 1-based line and child elements."""

    tag: str
    attrs: dict[str, str]
    line: int
    children: list[XmlElement] = field(default_factory=list)

    def describe(self) -> str:
        """``<zeno.survey name="search buoy">``: how messages name the node."""
        name = self.attrs.get("name") or self.attrs.get("ID")
        label = f" {'name' if 'name' in self.attrs else 'ID'}={json.dumps(name)}" if name else ""
        return f"<{self.tag}{label}>"


def parse_xml(text: str, where: str) -> XmlElement:
    """The element tree of an XML text, with lines; DTDs (and so entities) are refused.

    Raises:
        SpecError: the XML does not parse, declares a DTD, or nests deeper than ``MAX_XML_DEPTH``.
    """
    parser = xml.parsers.expat.ParserCreate()
    parser.ordered_attributes = False
    stack: list[XmlElement] = []
    roots: list[XmlElement] = []

    def start(tag: str, attrs: dict[str, str]) -> None:
        element = XmlElement(tag, dict(attrs), parser.CurrentLineNumber)
        if len(stack) >= MAX_XML_DEPTH:
            raise SpecError(f"nested deeper than {MAX_XML_DEPTH} levels", file=where, line=element.line)
        (stack[-1].children if stack else roots).append(element)
        stack.append(element)

    def end(_tag: str) -> None:
        stack.pop()

    def doctype(*_args: Any) -> None:
        raise SpecError("DOCTYPE refused: BT.CPP files need no DTD", file=where, line=parser.CurrentLineNumber)

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.StartDoctypeDeclHandler = doctype
    try:
        parser.Parse(text, True)
    except xml.parsers.expat.ExpatError as exc:
        problem = xml.parsers.expat.ErrorString(exc.code)
        raise SpecError(f"XML syntax error: {problem}", file=where, line=exc.lineno) from None
    return roots[0]


@dataclass(frozen=True)
class PortModel:
    """A port the file's TreeNodesModel declares for a node."""

    name: str
    direction: str
    type: str | None
    default: str | None


@dataclass(frozen=True)
class NodeModel:
    """A node the file's TreeNodesModel declares."""

    kind: str
    ports: dict[str, PortModel]
    line: int


@dataclass
class BtcppDocument:
    """A read BT.CPP v4 file: its BehaviorTrees by ID, its TreeNodesModel and the tree it names as main."""

    where: str
    trees: dict[str, XmlElement]
    models: dict[str, NodeModel]
    main: str | None


def read_document(path: Path, where: str) -> BtcppDocument:
    """Read and check the outline of a BT.CPP v4 file.

    Raises:
        SpecError: not a readable XML file, not ``<root BTCPP_format="4">``, two trees with one ID, a
            model entry without ID.
    """
    root = parse_xml(read_spec_text(path, where, limit=MAX_XML_BYTES), where)
    if root.tag != "root":
        raise SpecError(f"the top element must be <root>, got <{root.tag}>", file=where, line=root.line)
    if root.attrs.get("BTCPP_format") != BTCPP_FORMAT:
        got = root.attrs.get("BTCPP_format")
        raise SpecError(
            f'BTCPP_format must be "4", got {quote(got) if got is not None else "none"}',
            file=where,
            line=root.line,
            hint="BT.CPP v3 files convert with BT.CPP's convert_v3_to_v4.py",
        )
    trees: dict[str, XmlElement] = {}
    models: dict[str, NodeModel] = {}
    for child in root.children:
        if child.tag == "BehaviorTree":
            ident = child.attrs.get("ID")
            if not ident:
                raise SpecError("<BehaviorTree> without ID", file=where, line=child.line)
            if ident in trees:
                raise SpecError(
                    f"two BehaviorTrees with ID {quote(ident)} (also line {trees[ident].line})",
                    file=where,
                    line=child.line,
                )
            trees[ident] = child
        elif child.tag == "TreeNodesModel":
            models.update(_read_models(child, where))
        elif child.tag != "include":
            raise SpecError(f"unexpected <{child.tag}> under <root>", file=where, line=child.line)
        else:
            raise SpecError("<include> is not supported: give each file's trees itself", file=where, line=child.line)
    return BtcppDocument(where, trees, models, root.attrs.get("main_tree_to_execute"))


def _read_models(element: XmlElement, where: str) -> dict[str, NodeModel]:
    models: dict[str, NodeModel] = {}
    for entry in element.children:
        if entry.tag not in _MODEL_KINDS:
            raise SpecError(f"unexpected <{entry.tag}> in <TreeNodesModel>", file=where, line=entry.line)
        ident = entry.attrs.get("ID")
        if not ident:
            raise SpecError(f"<{entry.tag}> in <TreeNodesModel> without ID", file=where, line=entry.line)
        ports: dict[str, PortModel] = {}
        for port in entry.children:
            direction = _PORT_TAGS.get(port.tag)
            if direction is None or not port.attrs.get("name"):
                raise SpecError(
                    f"<{port.tag}> in the model of {quote(ident)}: expected input_port, output_port or inout_port "
                    "with a name",
                    file=where,
                    line=port.line,
                )
            name = port.attrs["name"]
            ports[name] = PortModel(name, direction, port.attrs.get("type"), port.attrs.get("default"))
        models[ident] = NodeModel(entry.tag, ports, entry.line)
    return models


# --------------------------------------------------------------------------- into the spec


def import_btcpp_trees(data: dict[str, Any], spec_path: Path, sources: SourceMap) -> tuple[dict[str, Any], list[Path]]:
    """The spec data with every ``{btcpp: FILE, id: ID}`` subtree replaced by the node data of that tree.

    Args:
        data: the spec's data (dataset files merged); not changed.
        spec_path: the spec file; XML files are relative to its folder.
        sources: where each node was written; the imported nodes' XML positions are added.

    Returns:
        The new data and the XML files read (the spec cache watches them).

    Raises:
        SpecError: one line naming the XML file, line and node (or the spec's entry) for the first problem.
    """
    trees = data.get("behavior_trees")
    if not isinstance(trees, dict) or not any(_is_entry(v) for v in trees.values()):
        return data, []
    from .yaml_read import location

    memory = data.get("memory")
    fields = {m.get("name") for m in memory if isinstance(m, dict)} if isinstance(memory, list) else set()
    entries: dict[str, tuple[Path, str]] = {}
    documents: dict[Path, BtcppDocument] = {}
    for name, entry in trees.items():
        if not _is_entry(entry):
            continue
        path = _entry_file(str(name), entry, spec_path, sources)
        if path not in documents:
            documents[path] = read_document(path, location(path))
        entries[str(name)] = (path, _entry_tree(str(name), entry, documents[path], sources))
    # A SubTree ID names the spec subtree imported from that tree of the same file, else the spec subtree itself.
    imported_as = {(path, ident): name for name, (path, ident) in entries.items()}
    converted = dict(trees)
    for name, (path, ident) in entries.items():
        document = documents[path]
        reader = _TreeReader(document, fields, functools.partial(_spec_name, imported_as, path), sources)
        root = document.trees[ident]
        converted[name] = reader.node(root.children[0], ("behavior_trees", name))
    return {**data, "behavior_trees": converted}, list(documents)


def _spec_name(imported_as: dict[tuple[Path, str], str], path: Path, ident: str) -> str:
    """The spec subtree a ``<SubTree ID>`` of the file at ``path`` names."""
    return imported_as.get((path, ident), ident)


def _is_entry(value: Any) -> bool:
    return isinstance(value, dict) and FILE_KEY in value


def _entry_error(message: str, name: str, key: str | None, sources: SourceMap, hint: str | None = None) -> SpecError:
    loc = ("behavior_trees", name, *((key,) if key else ()))
    file, line = sources.locate(loc)
    return SpecError(message, file=file, line=line, field=".".join(loc), hint=hint)


def _entry_file(name: str, entry: dict[str, Any], spec_path: Path, sources: SourceMap) -> Path:
    unknown = sorted(set(map(str, entry)) - {FILE_KEY, ID_KEY})
    if unknown:
        raise _entry_error(
            f"unknown key {quote(unknown[0])} of a BT.CPP subtree (known: {FILE_KEY}, {ID_KEY})",
            name,
            unknown[0],
            sources,
        )
    rel = entry[FILE_KEY]
    if not isinstance(rel, str) or not rel:
        raise _entry_error("must name an XML file, relative to the spec", name, FILE_KEY, sources)
    try:
        return contained_file(spec_path.parent, rel, field=f"behavior_trees.{name}.{FILE_KEY}")
    except SpecError as exc:
        raise _entry_error(exc.reason, name, FILE_KEY, sources, exc.hint) from None


def _entry_tree(name: str, entry: dict[str, Any], document: BtcppDocument, sources: SourceMap) -> str:
    ident = entry.get(ID_KEY)
    known = ", ".join(document.trees) or "none"
    if ident is None:
        ident = (
            document.main
            if document.main is not None
            else (next(iter(document.trees)) if len(document.trees) == 1 else None)
        )
        if ident is None:
            raise _entry_error(
                f"{document.where} holds several BehaviorTrees: name one with id (known: {known})", name, None, sources
            )
    if not isinstance(ident, str):
        raise _entry_error("must be the ID of a BehaviorTree of the file", name, ID_KEY, sources)
    if ident not in document.trees:
        raise _entry_error(
            f"no BehaviorTree {quote(ident)} in {document.where} (known: {known})", name, ID_KEY, sources
        )
    tree = document.trees[ident]
    if len(tree.children) != 1:
        raise SpecError(
            f'<BehaviorTree ID="{ident}"> must have exactly one child, has {len(tree.children)}',
            file=document.where,
            line=tree.line,
        )
    return ident


class _TreeReader:
    """Turns the elements of one BehaviorTree into spec node data, recording each node's XML line."""

    def __init__(
        self, document: BtcppDocument, fields: set[Any], subtree_name: Callable[[str], str], sources: SourceMap
    ) -> None:
        self.document = document
        self.fields = fields
        self.subtree_name = subtree_name
        self.sources = sources

    def error(self, element: XmlElement, problem: str, hint: str | None = None) -> SpecError:
        return SpecError(f"{element.describe()}: {problem}", file=self.document.where, line=element.line, hint=hint)

    def node(self, element: XmlElement, path: tuple[str, ...]) -> dict[str, Any]:
        node = self.convert(element, path)
        # The node's keys too: a tree's root has the path of its YAML entry, whose position stays the spec's.
        for key in (None, *node, *(("params",) if node["type"] == "behaviour" else ())):
            self.sources.add(path if key is None else (*path, key), (self.document.where, element.line))
        return node

    def convert(self, element: XmlElement, path: tuple[str, ...]) -> dict[str, Any]:
        kind = element.attrs.get("ID") if element.tag in _GENERIC_TAGS else element.tag
        if kind is None:
            raise self.error(element, f"<{element.tag}> needs an ID")
        attrs = {k: v for k, v in element.attrs.items() if not (element.tag in _GENERIC_TAGS and k == "ID")}
        for key in attrs:
            if key.startswith("_") and not (kind == "SubTree" and key == "_autoremap"):
                raise self.error(
                    element,
                    f"attribute {quote(key)} is not supported",
                    hint="BT.CPP's pre- and post-condition scripts have no mmframework equivalent",
                )
        named = {"name": attrs.pop("name")} if "name" in attrs else {}
        if kind == "SubTree":
            return self.subtree(element, attrs, named)
        if kind in {c for c in COMPOSITES.values()} or kind == PARALLEL:
            return self.composite(element, kind, attrs, named, path)
        if kind in DECORATORS.values():
            return self.decorator(element, kind, attrs, named, path)
        if kind in BTCPP_BUILTINS:
            raise self.error(
                element,
                f"BT.CPP's {kind} has no mmframework equivalent",
                hint=f"supported built-ins: {', '.join(_SUPPORTED)}",
            )
        return self.leaf(element, kind, attrs, named, path)

    def subtree(self, element: XmlElement, attrs: dict[str, str], named: dict[str, Any]) -> dict[str, Any]:
        attrs.pop("_autoremap", None)
        ident = element.attrs.get("ID")
        if not ident:
            raise self.error(element, "<SubTree> needs an ID")
        attrs.pop("ID", None)
        if element.children:
            raise self.error(element, "a SubTree has no children")
        if attrs:
            raise self.error(
                element,
                f"SubTree ports are not supported ({', '.join(attrs)})",
                hint="mmframework subtrees share the mission memory: give values to the leaves as ports",
            )
        return {"type": "subtree", "subtree": self.subtree_name(ident), **named}

    def children(self, element: XmlElement, path: tuple[str, ...]) -> list[dict[str, Any]]:
        if not element.children:
            raise self.error(element, "needs at least one child")
        return [self.node(child, (*path, "children", str(i))) for i, child in enumerate(element.children)]

    def composite(
        self, element: XmlElement, kind: str, attrs: dict[str, str], named: dict[str, Any], path: tuple[str, ...]
    ) -> dict[str, Any]:
        if kind != PARALLEL:
            self.no_other_ports(element, kind, attrs, set())
            spec_type, memory = next(key for key, value in COMPOSITES.items() if value == kind)
            return {"type": spec_type, **named, "memory": memory, "children": self.children(element, path)}
        self.no_other_ports(element, kind, attrs, {"success_count", "failure_count"})
        children = self.children(element, path)
        success = self.integer(element, attrs.get("success_count", "-1"), "success_count")
        failure = self.integer(element, attrs.get("failure_count", "1"), "failure_count")
        if success == len(children) and success != 1:
            success = -1
        policy = next((p for p, counts in PARALLEL_COUNTS.items() if counts == (success, failure)), None)
        if policy is None:
            raise self.error(
                element,
                f"a Parallel with success_count={success}, failure_count={failure} has no mmframework equivalent",
                hint="supported: success_count -1 (all) or 1, failure_count 1",
            )
        return {"type": "parallel", **named, "policy": policy, "children": children}

    def decorator(
        self, element: XmlElement, kind: str, attrs: dict[str, str], named: dict[str, Any], path: tuple[str, ...]
    ) -> dict[str, Any]:
        spec_type = next(key for key, value in DECORATORS.items() if value == kind)
        port = DECORATOR_PORTS.get(spec_type)
        self.no_other_ports(element, kind, attrs, {port[0]} if port else set())
        if len(element.children) != 1:
            raise self.error(element, f"a decorator needs exactly one child, has {len(element.children)}")
        node: dict[str, Any] = {"type": spec_type, **named}
        if port is not None:
            text = attrs.get(port[0])
            if text is None:
                raise self.error(element, f"missing port {quote(port[0])}")
            number = self.integer(element, text, port[0])
            if number < 1:
                raise self.error(element, f"{port[0]} must be at least 1, got {number}")
            node[port[1]] = number / 1000 if spec_type == "timeout" else number
        node["child"] = self.node(element.children[0], (*path, "child"))
        return node

    def leaf(
        self, element: XmlElement, kind: str, attrs: dict[str, str], named: dict[str, Any], path: tuple[str, ...]
    ) -> dict[str, Any]:
        model = self.document.models.get(kind)
        if model is not None and model.kind not in {"Action", "Condition"}:
            raise self.error(
                element,
                f"the custom {model.kind.lower()} {kind} has no mmframework implementation",
                hint=f"custom decorators mmframework knows: {', '.join(CUSTOM_DECORATORS)}",
            )
        if element.children:
            raise self.error(element, f"the leaf {kind} has {len(element.children)} children")
        params: dict[str, Any] = {}
        for key, text in attrs.items():
            port = model.ports.get(key) if model is not None else None
            if model is not None and port is None:
                declared = ", ".join(model.ports) or "none"
                raise self.error(
                    element, f"port {quote(key)} is not declared in the TreeNodesModel of {kind} (declared: {declared})"
                )
            if len(text) >= 3 and text.startswith("{") and text.endswith("}"):
                self.memory_port(element, key, text)
                continue
            try:
                params[key] = decode_value(text, port.type if port is not None else None)
            except ValueError as exc:
                raise self.error(element, f"port {quote(key)}: {exc}") from None
            self.sources.add((*path, "params", key), (self.document.where, element.line))
        if model is not None:
            for port in model.ports.values():
                memory_default = port.default is not None and port.default.startswith("{")
                if (
                    port.direction != "output"
                    and port.default is None
                    and port.name not in attrs
                    and not memory_default
                ):
                    raise self.error(element, f"missing port {quote(port.name)} (the model declares no default)")
        return {"type": "behaviour", "behaviour": kind, **named, **({"params": params} if params else {})}

    def memory_port(self, element: XmlElement, key: str, text: str) -> None:
        field = text[1:-1]
        if field != key:
            raise self.error(
                element,
                f"port {quote(key)} is remapped to {quote(text)}",
                hint="mmframework leaves read and write the memory field of the port's own name: write {" + key + "}",
            )
        if self.fields and field not in self.fields:
            raise self.error(element, f"port {quote(key)}: unknown memory field {quote(field)}")

    def no_other_ports(self, element: XmlElement, kind: str, attrs: dict[str, str], allowed: set[str]) -> None:
        for key in attrs:
            if key not in allowed:
                known = ", ".join(sorted(allowed)) or "none but name"
                raise self.error(element, f"{kind} has no port {quote(key)} (ports: {known})")

    def integer(self, element: XmlElement, text: str, port: str) -> int:
        if not _INT.fullmatch(text.strip()):
            raise self.error(element, f"port {quote(port)} must be an integer, got {quote(text)}")
        return int(text)


__all__ = [
    "BTCPP_BUILTINS",
    "BTCPP_FORMAT",
    "COMPOSITES",
    "CUSTOM_DECORATORS",
    "DECORATORS",
    "DECORATOR_PORTS",
    "JSON_TYPE",
    "PARALLEL",
    "PARALLEL_COUNTS",
    "STRING_TYPE",
    "BtcppDocument",
    "decode_value",
    "encode_value",
    "import_btcpp_trees",
    "parse_xml",
    "read_document",
]
