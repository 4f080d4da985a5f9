"""Readable, stable renderings of the spec's subtrees: ASCII for terminals and golden files, dot for graphviz.

Both walk the spec models (subtree references inlined, names from ``node_name``), so they show exactly the
names the built tree and its events use, with no status, colour or terminal detection.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING, Any

from mmframework.spec.models import BehaviourNode, CompositeNode, DecoratorNode, SubtreeRef

from .builder import node_name

if TYPE_CHECKING:
    from mmframework.spec.models import TreeNode, VehicleSpec

INDENT = "    "

ASCII_SYMBOLS = {
    "sequence": "[-]",
    "sequence_without_memory": "{-}",
    "selector": "[o]",
    "selector_without_memory": "{o}",
    "parallel": "/_/",
    "decorator": "-^-",
    "behaviour": "-->",
}
"""py_trees' ASCII symbols: ``[-]`` sequence, ``[o]`` selector, braces when without memory."""

# The classical BT symbols of the thesis (fig. 2): sequence, fallback, parallel, decorator.
_DOT_SYMBOLS = {"sequence": "→", "selector": "?", "parallel": "⇉", "decorator": "◊"}


def _params(params: dict[str, Any]) -> str:
    return " ".join(f"{k}={v!r}" for k, v in sorted(params.items()))


def _decorator_detail(node: DecoratorNode) -> str:
    if node.type == "retry":
        return f"retry, {node.attempts} attempts"
    if node.type == "repeat":
        return f"repeat, {node.attempts} successes"
    if node.type == "timeout":
        return f"timeout, {node.duration:g} s mission time"
    return node.type.replace("_", " ")


def _kind(node: CompositeNode | DecoratorNode) -> str:
    if isinstance(node, DecoratorNode):
        return "decorator"
    if node.type != "parallel" and not node.memory:
        return f"{node.type}_without_memory"
    return node.type


def _walk(spec: VehicleSpec, node: TreeNode, name: str, depth: int, ref: str | None) -> Iterator[tuple[int, str]]:
    """(depth, line text) for ``node`` and its descendants, references inlined."""
    if isinstance(node, SubtreeRef):
        target = spec.behavior_trees[node.subtree]
        yield from _walk(spec, target, node.name or node_name(target, root_of=node.subtree), depth, node.subtree)
        return
    suffix = f"  [subtree {ref}]" if ref is not None else ""
    if isinstance(node, BehaviourNode):
        params = f" {_params(node.params)}" if node.params else ""
        yield depth, f"{ASCII_SYMBOLS['behaviour']} {name} ({node.behaviour}{params}){suffix}"
        return
    symbol = ASCII_SYMBOLS[_kind(node)]
    if isinstance(node, DecoratorNode):
        detail = _decorator_detail(node)
        label = detail if name == node.type else f"{name} ({detail})"
        yield depth, f"{symbol} {label}{suffix}"
        yield from _walk(spec, node.child, node_name(node.child), depth + 1, None)
        return
    policy = f" ({node.policy})" if node.type == "parallel" else ""
    yield depth, f"{symbol} {name}{policy}{suffix}"
    for child in node.children:
        yield from _walk(spec, child, node_name(child), depth + 1, None)


def render_ascii(spec: VehicleSpec, subtree: str) -> str:
    """The subtree as an indented ASCII tree, one node per line, ending with a newline.

    Raises:
        KeyError: ``subtree`` is not in ``spec.behavior_trees``.
    """
    root = spec.behavior_trees[subtree]
    lines = _walk(spec, root, node_name(root, root_of=subtree), 0, None)
    return "".join(f"{INDENT * depth}{text}\n" for depth, text in lines)


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


class _DotWriter:
    def __init__(self, spec: VehicleSpec) -> None:
        self.spec = spec
        self.lines: list[str] = []
        self.count = 0

    def node(self, node: TreeNode, name: str) -> str:
        if isinstance(node, SubtreeRef):
            target = self.spec.behavior_trees[node.subtree]
            return self.node(target, node.name or node_name(target, root_of=node.subtree))
        ident = f"n{self.count}"
        self.count += 1
        if isinstance(node, BehaviourNode):
            label = f"{name}\n{node.behaviour}"
            self.lines.append(f"  {ident} [shape=ellipse, label={_quote(label)}];")
            return ident
        kind = "decorator" if isinstance(node, DecoratorNode) else node.type
        detail = f"\n{_decorator_detail(node)}" if isinstance(node, DecoratorNode) else ""
        shape = "hexagon" if kind == "decorator" else "box"
        label = f"{_DOT_SYMBOLS[kind]} {name}{detail}"
        self.lines.append(f"  {ident} [shape={shape}, label={_quote(label)}];")
        children = [node.child] if isinstance(node, DecoratorNode) else node.children
        for child in children:
            child_id = self.node(child, node_name(child))
            self.lines.append(f"  {ident} -> {child_id};")
        return ident


def render_dot(spec: VehicleSpec, subtrees: list[str]) -> str:
    """Graphviz dot text of the given subtrees (one graph, one root per subtree); needs no pydot.

    Raises:
        KeyError: a name not in ``spec.behavior_trees``.
    """
    writer = _DotWriter(spec)
    for subtree in subtrees:
        root = spec.behavior_trees[subtree]
        writer.node(root, node_name(root, root_of=subtree))
    header = [f"digraph {_quote(spec.vehicle.name)} {{", "  rankdir=TB;", '  node [fontname="Helvetica"];']
    return "\n".join([*header, *writer.lines, "}"]) + "\n"


__all__ = ["ASCII_SYMBOLS", "render_ascii", "render_dot"]
