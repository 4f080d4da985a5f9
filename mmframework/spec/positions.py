"""Line numbers of YAML nodes by dotted path, so errors can point at the offending line."""

from __future__ import annotations

import yaml


def node_lines(root: yaml.Node | None) -> dict[tuple[str, ...], int]:
    """Map each key path (mapping keys and list indexes as strings) to its 1-based line."""
    lines: dict[tuple[str, ...], int] = {}
    # An aliased node is walked once: following every alias would multiply the paths (an alias bomb).
    walked: set[int] = set()

    def walk(node: yaml.Node, path: tuple[str, ...]) -> None:
        lines.setdefault(path, node.start_mark.line + 1)
        if id(node) in walked:
            return
        walked.add(id(node))
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                child = (*path, str(key.value))
                lines[child] = key.start_mark.line + 1
                walk(value, child)
        elif isinstance(node, yaml.SequenceNode):
            for i, item in enumerate(node.value):
                walk(item, (*path, str(i)))

    if root is not None:
        walk(root, ())
    return lines


def line_of(lines: dict[tuple[str, ...], int], loc: tuple[str, ...]) -> int | None:
    """Line of the deepest existing prefix of ``loc`` (a missing key points at its parent)."""
    for end in range(len(loc), -1, -1):
        if loc[:end] in lines:
            return lines[loc[:end]]
    return None
