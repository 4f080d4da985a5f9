"""Loads a vehicle spec from YAML, turning every problem into one SpecError line with file and line."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from mmframework.errors import SpecError

from .models import VehicleSpec
from .positions import line_of, node_lines
from .yaml_guard import check_node_graph, read_spec_text


def _location(path: Path) -> str:
    try:
        return str(path.resolve().relative_to(Path.cwd()))
    except (ValueError, OSError, RuntimeError):  # outside the cwd, or a symlink loop
        return str(path)


# The C loader when PyYAML has libyaml; both are the safe loader (no python/ tags).
_SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def read_yaml(path: Path) -> tuple[Any, dict[tuple[str, ...], int]]:
    """Parse a YAML file with ``safe_load`` and return its data and the line of every node path."""
    where = _location(path)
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


def _clean_loc(raw: tuple[Any, ...]) -> tuple[str, ...]:
    """Drop the union tags pydantic inserts after every behavior-tree node position."""
    loc = [str(p) for p in raw]
    out: list[str] = []
    i = 0
    while i < len(loc):
        out.append(loc[i])
        at_node = (
            (len(out) == 2 and out[0] == "behavior_trees")
            or out[-1] == "child"
            or (len(out) >= 2 and out[-2] == "children")
        )
        if at_node and i + 1 < len(loc) and loc[i + 1] in _NODE_TAGS:
            i += 1
        i += 1
    return tuple(out)


def _node_tags() -> frozenset[str]:
    from typing import get_args

    from .models import BehaviourNode, CompositeNode, DecoratorNode, SubtreeRef

    return frozenset(
        t
        for m in (BehaviourNode, SubtreeRef, CompositeNode, DecoratorNode)
        for t in get_args(m.model_fields["type"].annotation)
    )


_NODE_TAGS = _node_tags()


def _first_error(exc: ValidationError) -> tuple[tuple[str, ...], str, str | None]:
    error = exc.errors(include_url=False)[0]
    loc = _clean_loc(error["loc"])
    kind = error["type"]
    msg = error["msg"]
    hint = None
    if kind == "extra_forbidden":
        msg = f"unknown key {loc[-1]!r}"
        hint = "check the spelling against schemas/vehicle.schema.json"
    elif kind == "missing":
        msg = f"missing required key {loc[-1]!r}"
    elif kind == "union_tag_invalid":
        msg = f"{msg}"
    elif "input" in error and not isinstance(error["input"], (dict, list)):
        msg = f"{msg} (got {error['input']!r})"
    msg = msg.replace("Value error, ", "")
    return loc, msg, hint


def load_spec(path: Path | str) -> VehicleSpec:
    """Load and validate a vehicle spec file (cached while the file is unchanged; specs are frozen).

    Raises:
        SpecError: one line naming file, line, dotted field path and a hint.
    """
    path = Path(path)
    try:
        stat = path.stat()
    except OSError:
        return _load_spec(path)
    return _load_cached(str(path.resolve()), str(path), stat.st_mtime_ns, stat.st_size)


@lru_cache(maxsize=32)
def _load_cached(resolved: str, given: str, mtime_ns: int, size: int) -> VehicleSpec:
    return _load_spec(Path(given))


def _load_spec(path: Path) -> VehicleSpec:
    where = _location(path)
    data, lines = read_yaml(path)
    if data is None:
        raise SpecError("empty spec file", file=where, hint="start from `mmf new-vehicle NAME`")
    if not isinstance(data, dict):
        raise SpecError(f"top level must be a mapping, got {type(data).__name__}", file=where, line=1)
    try:
        spec = VehicleSpec.model_validate(data, context={"spec_dir": path.parent})
    except ValidationError as exc:
        loc, msg, hint = _first_error(exc)
        raise SpecError(msg, file=where, line=line_of(lines, loc), field=".".join(loc) or None, hint=hint) from None
    except SpecError as exc:
        loc = tuple(exc.field.split(".")) if exc.field else ()
        raise SpecError(exc.reason, file=where, line=line_of(lines, loc), field=exc.field, hint=exc.hint) from None
    from .templates_check import check_templates

    check_templates(spec, path, lines)
    return spec
