"""Load a YAML file into a pydantic model with ``yaml.safe_load``, reporting the first problem as one line.

The node-to-line map is built only when validation fails: composing every file twice would double the
cost of the missions file's reloads.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from mmframework.errors import SpecError
from mmframework.spec.positions import line_of, node_lines

ModelT = TypeVar("ModelT", bound=BaseModel)


def read_text(path: Path, error: type[SpecError]) -> str:
    """The file's text.

    Raises:
        error: the file is missing or unreadable.
    """
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise error("file not found", file=str(path)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise error(f"cannot read file: {exc}", file=str(path)) from None


def _parse(text: str, where: str, error: type[SpecError]) -> Any:
    try:
        return yaml.safe_load(text)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        if "python/" in str(exc):
            raise error(
                "tag refused: only plain YAML is accepted",
                file=where,
                line=line,
                hint="remove the !!python tag; files are loaded with yaml.safe_load",
            ) from None
        problem = exc.problem or exc.context or "invalid YAML"
        raise error(f"YAML syntax error: {problem}", file=where, line=line) from None
    except yaml.YAMLError as exc:
        raise error(f"YAML error: {exc}", file=where) from None


def load_yaml_model(path: Path, model: type[ModelT], error: type[SpecError], *, text: str | None = None) -> ModelT:
    """Validate the YAML at ``path`` (or ``text`` read from it) against ``model``.

    Raises:
        error: one line ``file:line: dotted.field: message`` for the first problem found.
    """
    where = str(path)
    if text is None:
        text = read_text(path, error)
    data = _parse(text, where, error)
    if not isinstance(data, dict):
        raise error(f"top level must be a mapping, got {type(data).__name__}", file=where, line=1)
    try:
        return model.model_validate(data)
    except SpecError as exc:
        # Cross-reference checks raise SpecError with a dotted field; add the file and the line.
        loc = tuple(exc.field.split(".")) if exc.field else ()
        line = line_of(_lines(text), loc)
        raise error(exc.reason, file=where, line=line, field=exc.field, hint=exc.hint) from None
    except ValidationError as exc:
        first = exc.errors(include_url=False)[0]
        loc = tuple(str(p) for p in first["loc"])
        msg = str(first["msg"]).replace("Value error, ", "")
        if first["type"] == "extra_forbidden":
            msg = f"unknown key {loc[-1]!r}"
        elif first["type"] == "missing":
            msg = f"missing required key {loc[-1]!r}"
        elif "input" in first and not isinstance(first["input"], dict | list):
            msg = f"{msg} (got {first['input']!r})"
        raise error(msg, file=where, line=line_of(_lines(text), loc), field=".".join(loc) or None) from None


def _lines(text: str) -> dict[tuple[str, ...], int]:
    return node_lines(yaml.compose(text, Loader=yaml.SafeLoader))
