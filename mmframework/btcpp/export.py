"""A vehicle's behavior trees as one BehaviorTree.CPP v4 XML file (``mmf tree VEHICLE --format btcpp``).

The file holds a ``<BehaviorTree>`` per spec subtree (its ID the subtree's name), ``<SubTree>`` where the
spec references one, and a ``<BehaviorTree>`` per task tag that runs its operation's subtree with the
operation's parameters as SubTree ports (a tag named like its own parameterless subtree is that tree).
A ``<TreeNodesModel>`` declares every leaf with its ports and directions, and the two custom decorators
the spec has and BT.CPP lacks, so Groot2 opens the file and BT.CPP creates every tree. The node mapping
is ``mmframework.spec.btcpp``'s; docs/btcpp.md has the table.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from mmframework.bt.builder import behaviour_registry
from mmframework.spec.btcpp import (
    BTCPP_BUILTINS,
    BTCPP_FORMAT,
    COMPOSITES,
    CUSTOM_DECORATORS,
    DECORATOR_PORTS,
    DECORATORS,
    PARALLEL,
    PARALLEL_COUNTS,
    STRING_TYPE,
    encode_value,
)
from mmframework.spec.models import BehaviourNode, CompositeNode, DecoratorNode, SubtreeRef

from .errors import ExportError
from .ports import LeafModel, encode_param, leaf_model

if TYPE_CHECKING:
    from mmframework.spec.models import Operation, TreeNode, VehicleSpec

INDENT = "  "
_XML_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_.\-]*")
_PARAM_TYPES = {"str": STRING_TYPE, "int": "int", "float": "double", "bool": "bool"}


@dataclass(frozen=True)
class TaskTree:
    """The BehaviorTree a task tag runs: its ID and the subtree it names (the same when it is that tree)."""

    tag: str
    tree_id: str
    subtree: str


def task_trees(spec: VehicleSpec, operations: Iterable[Operation]) -> list[TaskTree]:
    """The tree ID of every operation with a subtree, in operation order.

    Raises:
        ExportError: a tag that is the name of a different subtree, or of its own subtree with parameters.
    """
    out: list[TaskTree] = []
    for op in operations:
        if op.subtree is None:
            continue
        if op.tag in spec.behavior_trees and (op.tag != op.subtree or _tag_ports(op)):
            msg = (
                f"task tag {op.tag!r} is also the name of subtree {op.tag!r}; BT.CPP needs one ID per BehaviorTree "
                f"(the tag runs {op.subtree!r}{' with parameters' if op.tag == op.subtree else ''})"
            )
            raise ExportError(msg)
        out.append(TaskTree(op.tag, op.tag, op.subtree))
    return out


def _tag_ports(op: Operation) -> dict[str, str]:
    ports: dict[str, str] = {}
    for parameter in op.parameters:
        if parameter.default is None:
            continue
        if parameter.name in {"name", "ID"} or not parameter.name[:1].isalpha():
            msg = f"operation {op.tag!r}: parameter {parameter.name!r} cannot be a BT.CPP port name"
            raise ExportError(msg)
        try:
            ports[parameter.name] = encode_value(parameter.default, _PARAM_TYPES[parameter.type])
        except ValueError as exc:
            msg = f"operation {op.tag!r}: parameter {parameter.name!r}: {exc}"
            raise ExportError(msg) from None
    return ports


def reachable_subtrees(spec: VehicleSpec, roots: Sequence[str]) -> list[str]:
    """``roots`` and every subtree they reference, directly or not, in spec order."""
    seen: set[str] = set()
    stack = list(roots)
    while stack:
        name = stack.pop()
        if name in seen:
            continue
        seen.add(name)
        stack.extend(ref.subtree for ref in _nodes(spec.behavior_trees[name]) if isinstance(ref, SubtreeRef))
    return [name for name in spec.behavior_trees if name in seen]


def _nodes(node: TreeNode) -> Iterator[TreeNode]:
    """``node`` and its descendants within one subtree (references not followed)."""
    yield node
    if isinstance(node, CompositeNode):
        for child in node.children:
            yield from _nodes(child)
    elif isinstance(node, DecoratorNode):
        yield from _nodes(node.child)


def export_btcpp(
    spec: VehicleSpec,
    behaviours: Any,
    operations: Sequence[Operation],
    *,
    only: str | None = None,
) -> str:
    """The BT.CPP v4 XML text of a vehicle's trees.

    Args:
        spec: the vehicle spec.
        behaviours: a ``PluginHost``, its behaviour registry or a mapping: the leaves' factories (for ports).
        operations: the operations whose tags get a tree (the spec's and a plugin's ``extra_operations``).
        only: a task tag or subtree name: export that tree and the subtrees it reaches, with it as
            ``main_tree_to_execute``; None exports every tag and subtree.

    Raises:
        ExportError: a tree BT.CPP cannot carry faithfully (see ``task_trees`` and the leaf ports).
        KeyError: ``only`` is neither a tag of ``operations`` nor a subtree (the CLI checks this first).
    """
    registry = behaviour_registry(behaviours)
    tasks = task_trees(spec, operations)
    if only is None:
        subtrees, main = list(spec.behavior_trees), None
    elif only in spec.behavior_trees:
        subtrees, main = reachable_subtrees(spec, [only]), only
        tasks = [t for t in tasks if t.tag == only]
    else:
        chosen = [t for t in tasks if t.tag == only]
        if not chosen:
            raise KeyError(only)
        tasks, main = chosen, only
        subtrees = reachable_subtrees(spec, [chosen[0].subtree])
    by_tag = {op.tag: op for op in operations}
    writer = _Writer(spec, registry, subtrees)
    head = f'<root BTCPP_format="{BTCPP_FORMAT}"' + (f' main_tree_to_execute="{_escape(main)}"' if main else "") + ">"
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', head]
    for task in tasks:
        if task.tag == task.subtree:
            continue  # the subtree's own BehaviorTree is the tag's
        ports = "".join(f' {k}="{_escape(v)}"' for k, v in _tag_ports(by_tag[task.tag]).items())
        lines += [
            f'{INDENT}<!-- task tag "{_comment(task.tag)}" -->',
            f'{INDENT}<BehaviorTree ID="{_escape(task.tree_id)}">',
            f'{INDENT * 2}<SubTree ID="{_escape(task.subtree)}"{ports}/>',
            f"{INDENT}</BehaviorTree>",
        ]
    for name in subtrees:
        runs = [t.tag for t in tasks if t.subtree == name]
        note = f"subtree {name}" + (f", runs: {', '.join(runs)}" if runs else "")
        lines += [f"{INDENT}<!-- {_comment(note)} -->", f'{INDENT}<BehaviorTree ID="{_escape(name)}">']
        lines += writer.node(spec.behavior_trees[name], 2)
        lines.append(f"{INDENT}</BehaviorTree>")
    lines += writer.model()
    lines.append("</root>")
    return "\n".join(lines) + "\n"


class _Writer:
    """Writes nodes and collects what the TreeNodesModel must declare."""

    def __init__(self, spec: VehicleSpec, registry: Any, subtrees: list[str]) -> None:
        self.spec = spec
        self.registry = registry
        memory_types = {f.name: f.type for f in spec.memory}
        uses: dict[str, list[dict[str, Any]]] = {}
        self.custom: set[str] = set()
        for name in subtrees:
            for node in _nodes(spec.behavior_trees[name]):
                if isinstance(node, BehaviourNode):
                    uses.setdefault(node.behaviour, []).append(node.params)
                elif isinstance(node, DecoratorNode) and DECORATORS[node.type] in CUSTOM_DECORATORS:
                    self.custom.add(DECORATORS[node.type])
        self.leaves: dict[str, LeafModel] = {}
        for behaviour, params in uses.items():
            factory = registry.get(behaviour)
            if factory is None:
                known = ", ".join(sorted(registry)) or "none registered"
                msg = f"unknown behaviour {behaviour!r} (known: {known})"
                raise ExportError(msg)
            if behaviour in BTCPP_BUILTINS or behaviour in spec.behavior_trees:
                msg = f"behaviour {behaviour!r} has the name of a BT.CPP built-in or a subtree: BT.CPP needs it unique"
                raise ExportError(msg)
            self.leaves[behaviour] = leaf_model(behaviour, factory, params, memory_types)

    def node(self, node: TreeNode, depth: int) -> list[str]:
        pad = INDENT * depth
        name = f' name="{_escape(node.name)}"' if node.name else ""
        if isinstance(node, SubtreeRef):
            return [f'{pad}<SubTree ID="{_escape(node.subtree)}"{name}/>']
        if isinstance(node, BehaviourNode):
            return [f"{pad}{self.leaf(node, name)}"]
        if isinstance(node, CompositeNode):
            if node.type == "parallel":
                success, failure = PARALLEL_COUNTS[node.policy]
                tag, ports = PARALLEL, f' success_count="{success}" failure_count="{failure}"'
            else:
                tag, ports = COMPOSITES[(node.type, node.memory)], ""
            inner = [line for child in node.children for line in self.node(child, depth + 1)]
            return [f"{pad}<{tag}{name}{ports}>", *inner, f"{pad}</{tag}>"]
        tag = DECORATORS[node.type]
        ports = ""
        if node.type in DECORATOR_PORTS:
            port = DECORATOR_PORTS[node.type][0]
            ports = f' {port}="{_milliseconds(node.duration) if node.type == "timeout" else node.attempts}"'
        return [f"{pad}<{tag}{name}{ports}>", *self.node(node.child, depth + 1), f"{pad}</{tag}>"]

    def leaf(self, node: BehaviourNode, name: str) -> str:
        model = self.leaves[node.behaviour]
        attrs = "".join(
            f' {key}="{_escape(encode_param(node.behaviour, key, value, model.port(key)))}"'
            for key, value in node.params.items()
        )
        attrs += "".join(f' {p.name}="{{{p.name}}}"' for p in model.ports if p.memory)
        if _XML_NAME.fullmatch(node.behaviour):
            return f"<{node.behaviour}{name}{attrs}/>"
        return f'<{model.kind} ID="{_escape(node.behaviour)}"{name}{attrs}/>'

    def model(self) -> list[str]:
        lines = [f"{INDENT}<TreeNodesModel>"]
        for behaviour in sorted(self.leaves):
            leaf = self.leaves[behaviour]
            lines.append(
                f'{INDENT * 2}<{leaf.kind} ID="{_escape(behaviour)}">'
                if leaf.ports
                else f'{INDENT * 2}<{leaf.kind} ID="{_escape(behaviour)}"/>'
            )
            for port in leaf.ports:
                default = f' default="{_escape(port.default)}"' if port.default is not None else ""
                head = f'{INDENT * 3}<{port.direction}_port name="{port.name}" type="{_escape(port.type)}"{default}'
                lines.append(
                    f"{head}>{_escape(port.description)}</{port.direction}_port>" if port.description else f"{head}/>"
                )
            if leaf.ports:
                lines.append(f"{INDENT * 2}</{leaf.kind}>")
        for decorator in sorted(self.custom):
            lines += [
                f"{INDENT * 2}<!-- custom: {_comment(CUSTOM_DECORATORS[decorator])} -->",
                f'{INDENT * 2}<Decorator ID="{decorator}"/>',
            ]
        lines.append(f"{INDENT}</TreeNodesModel>")
        return lines


def _milliseconds(seconds: float) -> int:
    ms = seconds * 1000
    if abs(ms - round(ms)) > 1e-6:
        msg = f"a timeout of {seconds:g} s is not a whole number of milliseconds, as BT.CPP's Timeout msec must be"
        raise ExportError(msg)
    return round(ms)


def _escape(text: str) -> str:
    """Text for a double-quoted attribute; newlines and tabs as character references, so they read back."""
    return (
        text.replace("&", "&amp;")
        .replace("<", "&lt;")
        .replace(">", "&gt;")
        .replace('"', "&quot;")
        .replace("\n", "&#10;")
        .replace("\r", "&#13;")
        .replace("\t", "&#9;")
    )


def _comment(text: str) -> str:
    return text.replace("--", "- -").replace("\n", " ")


__all__ = ["TaskTree", "export_btcpp", "reachable_subtrees", "task_trees"]
