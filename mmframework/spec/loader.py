"""Loads a vehicle spec from YAML, turning every problem into one SpecError line with file and line."""

from __future__ import annotations

import contextlib
import threading
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from mmframework.errors import SpecError

from .btcpp import import_btcpp_trees
from .data_files import SourceMap, merge_dataset_files
from .models import VehicleSpec
from .yaml_read import location, read_yaml


def clean_loc(raw: tuple[Any, ...]) -> tuple[str, ...]:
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
    loc = clean_loc(error["loc"])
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
    """Load and validate a vehicle spec file and its data files (cached while none of them changes).

    Raises:
        SpecError: one line naming file, line, dotted field path and a hint.
    """
    path = Path(path)
    stamp = _stamp(path)
    if stamp is None:
        return _load_spec(path)[0]
    key = (str(path.resolve()), str(path))
    cached = _CACHE.get(key)
    if cached is not None and cached[0] == stamp and all(_stamp(p) == s for p, s in cached[1]):
        return cached[2]
    spec, files = _load_spec(path)
    with _CACHE_LOCK:  # a process may load specs from several threads (the manager and the web console run some)
        if len(_CACHE) >= _CACHE_SIZE:
            _CACHE.pop(next(iter(_CACHE)))
        _CACHE[key] = (stamp, [(f, _stamp(f)) for f in files], spec)
    return spec


_CACHE_SIZE = 32
# Specs are frozen, so a cached one is shared; it stays while the spec and every data file keep their stamp.
_CACHE: dict[tuple[str, str], tuple[tuple[int, int], list[tuple[Path, tuple[int, int] | None]], VehicleSpec]] = {}
_CACHE_LOCK = threading.Lock()


def _stamp(path: Path) -> tuple[int, int] | None:
    try:
        info = path.stat()
    except OSError:
        return None
    return info.st_mtime_ns, info.st_size


def read_sources(path: Path) -> SourceMap:
    """Where each node of the spec at ``path`` and its data files was written (for locating later errors).

    A spec that does not read gives an empty map: this is only called while reporting another error.
    """
    where = location(path)
    try:
        data, lines = read_yaml(path)
        if not isinstance(data, dict):
            return SourceMap(where, lines)
        merged, sources = merge_dataset_files(data, path, where, lines)
    except SpecError:
        return SourceMap(where, {})
    with contextlib.suppress(SpecError):  # the positions recorded before the problem are kept
        import_btcpp_trees(merged, path, sources)
    return sources


def one_file_data(path: Path) -> dict[str, Any]:
    """The spec at ``path`` as one mapping: its dataset files merged in and its ``data`` section dropped.

    Written out, it loads from any folder as a one-file spec with the same hash (prompt template overrides
    still name files relative to the spec; a fitted novelty limit, which needs the development sets, is
    dropped). Tools and tests that rewrite a spec start from it.

    Raises:
        SpecError: the spec or a data file does not read, or the spec is not a mapping.
    """
    where = location(path)
    data, lines = read_yaml(path)
    if not isinstance(data, dict):
        raise SpecError("top level must be a mapping", file=where, line=1)
    merged, _ = merge_dataset_files(data, path, where, lines)
    merged.pop("data", None)
    confidence = merged.get("confidence")
    if isinstance(confidence, dict) and confidence.get("novelty_limit") == "fitted":
        # A fitted limit is fitted on the development sets of the dropped data section; the copy decides as the
        # thesis does (confidence is no part of the model's hash).
        confidence["novelty_limit"] = None
    return merged


def _load_spec(path: Path) -> tuple[VehicleSpec, list[Path]]:
    where = location(path)
    data, lines = read_yaml(path)
    if data is None:
        raise SpecError("empty spec file", file=where, hint="start from `mmf new-vehicle NAME`")
    if not isinstance(data, dict):
        raise SpecError(f"top level must be a mapping, got {type(data).__name__}", file=where, line=1)
    data, sources = merge_dataset_files(data, path, where, lines)
    data, xml_files = import_btcpp_trees(data, path, sources)
    try:
        spec = VehicleSpec.model_validate(data, context={"spec_dir": path.parent})
    except ValidationError as exc:
        loc, msg, hint = _first_error(exc)
        file, line = sources.locate(loc)
        raise SpecError(msg, file=file, line=line, field=".".join(loc) or None, hint=hint) from None
    except SpecError as exc:
        loc = tuple(exc.field.split(".")) if exc.field else ()
        file, line = sources.locate(loc)
        raise SpecError(exc.reason, file=file, line=line, field=exc.field, hint=exc.hint) from None
    return spec, [*(path.parent / name for name in spec.data.dataset), *xml_files]
