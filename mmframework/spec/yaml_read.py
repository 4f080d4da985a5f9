"""Reads a YAML file of the spec's family (spec, data file, session script): safe, guarded, with line numbers.

Its own module, below the loader, so that the data-file merge and the BT.CPP import read files as the loader
does without importing it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from mmframework.errors import SpecError

from .positions import node_lines
from .yaml_guard import check_node_graph, read_spec_text


def location(path: Path) -> str:
    """``path`` as errors name it: relative to the working folder when it lies inside it."""
    try:
        return str(path.resolve().relative_to(Path.cwd()))
    except (ValueError, OSError, RuntimeError):  # outside the cwd, or a symlink loop
        return str(path)


# The C loader when PyYAML has libyaml; both are the safe loader (no python/ tags).
_SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def read_yaml(path: Path) -> tuple[Any, dict[tuple[str, ...], int]]:
    """Parse a YAML file with ``safe_load`` and return its data and the line of every node path."""
    where = location(path)
    text = read_spec_text(path, where)
    try:
        # One parse: compose the node tree (for line numbers), check it, then construct plain data from it.
        loader = _SafeLoader(text)
        try:
            node = loader.get_single_node()
            check_node_graph(node, where)
            data = loader.construct_document(node) if node is not None else None
        finally:
            loader.dispose()
        lines = node_lines(node)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = exc.problem or exc.context or "invalid YAML"
        hint = None
        if "python/" in str(exc):
            problem = "tag refused: only plain YAML is accepted"
            hint = "remove the !!python tag; specs are loaded with yaml.safe_load"
        raise SpecError(f"YAML syntax error: {problem}", file=where, line=line, hint=hint) from None
    except yaml.YAMLError as exc:
        raise SpecError(f"YAML error: {exc}", file=where) from None
    except RecursionError:
        raise SpecError("YAML nested too deeply", file=where) from None
    return data, lines
