"""Guards around reading a YAML spec: only regular files of bounded size, no duplicate keys, no alias bombs.

PyYAML keeps the last of two equal keys and shares aliased nodes, so a second ``survey:`` subtree silently
replaces the first and nine nested lists of nine aliases ("billion laughs") expand to 10^9 items for
anything that walks the data. Both are checked on the composed node graph, before any data is built.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

import yaml

from mmframework.errors import SpecError

MAX_SPEC_BYTES = 8 * 1024 * 1024
"""Largest spec file read (the bundled Zeno spec is about 160 kB)."""

MAX_EXPANDED_NODES = 2_000_000
"""Most YAML nodes the document may expand to once every alias is followed (Zeno: about 40,000)."""

MAX_DEPTH = 200
"""Deepest nesting of mappings and lists accepted (a spec needs about 20 levels)."""

_KINDS = (
    (stat.S_ISDIR, "a folder"),
    (stat.S_ISFIFO, "a FIFO (named pipe)"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISSOCK, "a socket"),
)


def read_spec_text(path: Path, where: str, *, limit: int = MAX_SPEC_BYTES) -> str:
    """The UTF-8 text of ``path``, refusing anything but a regular file of at most ``limit`` bytes.

    Raises:
        SpecError: missing, not a regular file (FIFO, device, folder), too large, unreadable or not UTF-8.
    """
    try:
        info = path.stat()
    except FileNotFoundError:
        if path.is_symlink():
            raise SpecError("broken symlink: its target does not exist", file=where) from None
        raise SpecError("file not found", file=where) from None
    except OSError as exc:
        # A symlink loop (ELOOP) or a path through a file (ENOTDIR) lands here.
        raise SpecError(f"cannot read file: {exc.strerror or exc}", file=where) from None
    if not stat.S_ISREG(info.st_mode):
        kind = next((name for test, name in _KINDS if test(info.st_mode)), "not a regular file")
        raise SpecError(f"not a regular file: {kind}", file=where, hint="give the path of a vehicle.yaml file")
    if info.st_size > limit:
        raise SpecError(f"file too large: {info.st_size} bytes (at most {limit})", file=where)
    try:
        # O_NONBLOCK: a file swapped for a FIFO after the check must not hang the open.
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        with os.fdopen(fd, "rb") as handle:
            if not stat.S_ISREG(os.fstat(handle.fileno()).st_mode):
                raise SpecError("not a regular file", file=where)
            raw = handle.read(limit + 1)
    except OSError as exc:
        raise SpecError(f"cannot read file: {exc.strerror or exc}", file=where) from None
    if len(raw) > limit:
        raise SpecError(f"file too large: more than {limit} bytes", file=where)
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise SpecError(f"not UTF-8 text (byte {exc.start})", file=where, line=line) from None


def check_node_graph(root: yaml.Node | None, where: str) -> None:
    """Refuse duplicate mapping keys, recursive aliases, deep nesting and documents that expand too far.

    Raises:
        SpecError: naming the line of the problem (both lines for a duplicate key).
    """
    if root is None:
        return
    expanded: dict[int, int] = {}  # id(node) -> nodes it expands to, aliases followed
    on_path: set[int] = set()
    # Iterative depth-first walk: a hostile file must not exhaust the Python stack.
    stack: list[tuple[yaml.Node, int, bool]] = [(root, 1, False)]
    while stack:
        node, depth, done = stack.pop()
        key = id(node)
        children = _children(node)
        if done:
            on_path.discard(key)
            total = 1 + sum(expanded[id(c)] for c in children)
            if total > MAX_EXPANDED_NODES:
                raise SpecError(
                    f"YAML aliases expand to more than {MAX_EXPANDED_NODES} nodes",
                    file=where,
                    line=node.start_mark.line + 1,
                    hint="an alias bomb? write the values out instead of nesting aliases",
                )
            expanded[key] = total
            continue
        if key in expanded:
            continue
        if key in on_path:
            raise SpecError("recursive YAML alias", file=where, line=node.start_mark.line + 1)
        if depth > MAX_DEPTH:
            raise SpecError(f"nested deeper than {MAX_DEPTH} levels", file=where, line=node.start_mark.line + 1)
        if isinstance(node, yaml.MappingNode):
            _check_duplicate_keys(node, where)
        on_path.add(key)
        stack.append((node, depth, True))
        stack.extend((child, depth + 1, False) for child in children if id(child) not in expanded)


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    return []


def _check_duplicate_keys(node: yaml.MappingNode, where: str) -> None:
    seen: dict[tuple[str, str], int] = {}
    for key, _ in node.value:
        # Merge keys (<<) may repeat and are overridden by explicit keys by design.
        if not isinstance(key, yaml.ScalarNode) or key.tag == "tag:yaml.org,2002:merge":
            continue
        line = key.start_mark.line + 1
        ident = (key.tag, str(key.value))
        if ident in seen:
            raise SpecError(
                f"duplicate key {_short(str(key.value))!r} (also on line {seen[ident]})",
                file=where,
                line=line,
                hint="YAML would silently keep only the last one",
            )
        seen[ident] = line


def _short(text: str, limit: int = 80) -> str:
    return text if len(text) <= limit else text[:limit] + "..."
