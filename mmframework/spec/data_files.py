"""Data files a spec names under ``data.dataset``: merged into its ``dataset`` section before validation.

A vehicle spec keeps the domain (operations, trees, memory, manager, model); the thousands of dataset
phrasings live in files beside it, as Rasa keeps ``domain.yml`` apart from ``data/*.yml``. Each data file
is a YAML mapping of ``dataset`` keys. Merging keeps the parsed spec identical to the one-file form, so
the spec hash and the dataset do not depend on where a key is written:

- a key given once (in the spec or in one file) is taken as it is;
- a mapping given in several places (``requests``) is merged, a name given twice is refused;
- a list given in several places (``plans``) is joined in order: the spec's items, then each file's;
- a scalar given twice is refused.

Every data file is read with the spec's guards (regular file, size, duplicate keys, alias bombs) and
must lie inside the spec's folder or its plugin package. Positions are kept per file, so a validation
error in a data file names that file and line.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from mmframework.errors import SpecError, quote

from .paths import contained_file
from .positions import line_of

Position = tuple[str, int]
"""A file (as shown in messages) and a 1-based line."""

DATA_KEY = "data"
DATASET_FILES_KEY = "dataset"
MAX_DATA_FILES = 200
"""Most dataset files one spec may name (one per pattern group is far fewer)."""


class SourceMap:
    """Where each node of the merged spec was written: dotted key path to file and line."""

    def __init__(self, where: str, lines: dict[tuple[str, ...], int]) -> None:
        self.spec_file = where
        self._at: dict[tuple[str, ...], Position] = {path: (where, line) for path, line in lines.items()}

    def add(self, path: tuple[str, ...], position: Position) -> None:
        """Record ``path``'s position unless an earlier file already placed it (the spec's keys win)."""
        self._at.setdefault(path, position)

    def locate(self, loc: tuple[str, ...]) -> tuple[str, int | None]:
        """The file and line of the deepest recorded prefix of ``loc``; the spec and no line for none."""
        for end in range(len(loc), -1, -1):
            if loc[:end] in self._at:
                return self._at[loc[:end]]
        return self.spec_file, None


def dataset_file_names(data: dict[str, Any], where: str, lines: dict[tuple[str, ...], int]) -> list[str]:
    """The files ``data.dataset`` names, checked to be a list of strings.

    Raises:
        SpecError: the entry is not a list of strings, or names too many files.
    """
    section = data.get(DATA_KEY)
    if not isinstance(section, dict) or section.get(DATASET_FILES_KEY) is None:
        return []
    names = section[DATASET_FILES_KEY]
    field = (DATA_KEY, DATASET_FILES_KEY)
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise SpecError(
            "must be a list of file names, relative to the spec",
            file=where,
            line=line_of(lines, field),
            field=".".join(field),
        )
    if len(names) > MAX_DATA_FILES:
        raise SpecError(
            f"names {len(names)} files (at most {MAX_DATA_FILES})",
            file=where,
            line=line_of(lines, field),
            field=".".join(field),
        )
    return names


def merge_dataset_files(
    data: dict[str, Any], spec_path: Path, where: str, lines: dict[tuple[str, ...], int]
) -> tuple[dict[str, Any], SourceMap]:
    """The spec's data with every ``data.dataset`` file merged into ``dataset``, and where each node came from.

    Raises:
        SpecError: a file outside the spec's folder and package, unreadable, not a mapping, or giving a
            name or a scalar twice; the message names the file and line.
    """
    from .yaml_read import location, read_yaml

    sources = SourceMap(where, lines)
    names = dataset_file_names(data, where, lines)
    if not names:
        return data, sources
    dataset = data.get("dataset")
    if dataset is None:
        dataset = {}
    elif not isinstance(dataset, dict):
        raise SpecError(
            "dataset must be a mapping when data.dataset names files",
            file=where,
            line=line_of(lines, ("dataset",)),
            field="dataset",
        )
    merged = {**data, "dataset": dict(dataset)}
    for index, name in enumerate(names):
        field = f"{DATA_KEY}.{DATASET_FILES_KEY}.{index}"
        try:
            path = contained_file(spec_path.parent, name, field=field)
        except SpecError as exc:
            line = line_of(lines, tuple(field.split(".")))
            raise SpecError(exc.reason, file=where, line=line, field=field, hint=exc.hint) from None
        file_where = location(path)
        content, file_lines = read_yaml(path)
        if content is None:
            continue  # an empty data file adds nothing
        if not isinstance(content, dict):
            raise SpecError(
                f"a dataset file must be a mapping of dataset keys, got {type(content).__name__}",
                file=file_where,
                line=1,
            )
        _merge_into(merged["dataset"], content, sources, file_where, file_lines)
    return merged, sources


def _merge_into(
    dataset: dict[str, Any],
    content: dict[str, Any],
    sources: SourceMap,
    where: str,
    lines: dict[tuple[str, ...], int],
) -> None:
    for key, value in content.items():
        key = str(key)
        shift = 0
        if key not in dataset:
            dataset[key] = value
        elif isinstance(dataset[key], dict) and isinstance(value, dict):
            joined = dict(dataset[key])
            for name, item in value.items():
                if name in joined:
                    raise _given_twice(("dataset", key, str(name)), sources, where, lines, (key, str(name)))
                joined[name] = item
            dataset[key] = joined
        elif isinstance(dataset[key], list) and isinstance(value, list):
            shift = len(dataset[key])
            dataset[key] = [*dataset[key], *value]
        else:
            raise _given_twice(("dataset", key), sources, where, lines, (key,))
        for path, line in lines.items():
            if not path or path[0] != key:
                continue
            if shift and len(path) >= 2:
                path = (key, str(int(path[1]) + shift), *path[2:])
            sources.add(("dataset", *path), (where, line))


def _given_twice(
    merged_path: tuple[str, ...],
    sources: SourceMap,
    where: str,
    lines: dict[tuple[str, ...], int],
    path: tuple[str, ...],
) -> SpecError:
    first_file, first_line = sources.locate(merged_path)
    first = f"{first_file}:{first_line}" if first_line else first_file
    return SpecError(
        f"{quote(path[-1])} is given twice (also at {first})",
        file=where,
        line=line_of(lines, path),
        field=".".join(merged_path),
        hint="give each dataset key once: in the spec or in one data file",
    )
