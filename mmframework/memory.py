"""Mission memory: the spec's typed fields, their context sentences and the keyword filter."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from functools import lru_cache
from pathlib import Path
from typing import Any

import jinja2
import jinja2.meta

from mmframework.errors import MmfError, SpecError, quote
from mmframework.fileio import write_json_atomic
from mmframework.spec.keywords import any_keyword_pattern, keyword_in
from mmframework.spec.models import VehicleSpec
from mmframework.spec.values import check_memory_value
from mmframework.templating import environment, render_string


def selected_fields(spec: VehicleSpec, command: str, *, filtering: bool | None = None) -> list[str]:
    """Names of the memory fields the keyword filter puts in the context of ``command``, in spec order."""
    enabled = spec.keyword_filters.enabled if filtering is None else filtering
    text = command.lower()
    chosen = []
    for field in spec.memory:
        keywords = spec.keyword_filters.fields.get(field.name)
        if not enabled or keywords is None or any_keyword_pattern(tuple(keywords)).search(text) is not None:
            chosen.append(field.name)
    return chosen


class MissionMemory:
    """The current values of a vehicle's memory fields; mutable, validated on every write."""

    def __init__(self, spec: VehicleSpec, values: Mapping[str, Any] | None = None) -> None:
        self.spec = spec
        self._values: dict[str, Any] = {f.name: _copy(f.default) for f in spec.memory}
        if values:
            self.update(values)

    @classmethod
    def defaults(cls, spec: VehicleSpec) -> MissionMemory:
        """A memory holding every field's default."""
        return cls(spec)

    def __getitem__(self, name: str) -> Any:
        return self._values[name]

    def as_dict(self) -> dict[str, Any]:
        """A copy of all values."""
        return {k: _copy(v) for k, v in self._values.items()}

    def update(self, values: Mapping[str, Any], *, source: str = "memory") -> None:
        """Set several fields at once; unknown fields and wrong types raise MmfError, leaving memory unchanged."""
        checked = {}
        for name, value in values.items():
            try:
                field = self.spec.memory_field(name)
            except KeyError:
                known = ", ".join(f.name for f in self.spec.memory)
                raise MmfError(f"{source}: unknown memory field {quote(name)} (known: {known})") from None
            try:
                check_memory_value(field, value, where=f"{source}.{name}")
            except ValueError as exc:
                raise MmfError(str(exc)) from None
            checked[name] = _copy(value)
        self._values.update(checked)

    def reset(self) -> None:
        """Every field back to its default."""
        self._values = {f.name: _copy(f.default) for f in self.spec.memory}

    def sentence(self, name: str) -> str:
        """The field's context sentence, rendered from its template (may be empty)."""
        field = self.spec.memory_field(name)
        values = {**self._values, "value": self._values[name]}
        where = f"memory.{name}.render"
        names = _template_names(field.render)
        if names is not None and all(n in values for n in names):
            # The type is part of the key: True == 1, but "{{ value }}" renders them differently.
            key = tuple((n, type(values[n]).__name__, _frozen(values[n])) for n in names)
            try:
                return _render_sentence(field.render, where, key)
            except TypeError:  # an unhashable value: render without the cache
                pass
        return " ".join(render_string(field.render, values, where=where).split())

    def context(self, command: str, *, filtering: bool | None = None) -> list[str]:
        """The sentences of the fields the keyword filter selects for ``command`` (empty ones dropped)."""
        sentences = (self.sentence(n) for n in selected_fields(self.spec, command, filtering=filtering))
        return [s for s in sentences if s]

    def save(self, path: Path) -> None:
        """Write the memory as JSON atomically, so a kill mid-write never leaves a broken file."""
        write_json_atomic(path, self._values)

    @classmethod
    def load(cls, spec: VehicleSpec, path: Path) -> MissionMemory:
        """Read a memory JSON file (a mapping of field to value; missing fields keep defaults)."""
        from mmframework.fileio import parse_json, read_input_text

        data = parse_json(read_input_text(path, "memory file"), str(path), "memory file")
        if not isinstance(data, dict):
            raise MmfError(f"{path}: memory file must hold a JSON object of field to value")
        return cls(spec, data)


def join_context(sentences: Iterable[str]) -> str:
    """Join context sentences into one line, each ending with a full stop."""
    parts = [s if s.endswith((".", "!", "?")) else s + "." for s in sentences]
    return " ".join(parts)


@lru_cache(maxsize=512)
def _template_names(source: str) -> tuple[str, ...] | None:
    """The names a sentence template reads; None when it does not parse (rendering reports that)."""
    try:
        return tuple(sorted(jinja2.meta.find_undeclared_variables(environment().parse(source))))
    except jinja2.TemplateSyntaxError:
        return None


# The dataset builder renders the same few sentences thousands of times; a sentence depends only on
# the values its template reads, so it is cached on those.
@lru_cache(maxsize=8192)
def _render_sentence(source: str, where: str, key: tuple[tuple[str, str, Any], ...]) -> str:
    values = {name: list(value) if kind == "list" else value for name, kind, value in key}
    return " ".join(render_string(source, values, where=where).split())


def _frozen(value: Any) -> Any:
    return tuple(value) if isinstance(value, list) else value


def _copy(value: Any) -> Any:
    return list(value) if isinstance(value, list) else value


__all__ = ["MissionMemory", "SpecError", "join_context", "keyword_in", "selected_fields"]
