"""Development sets: commands written outside the spec, turned into external test-file cases.

A development set chooses models, data and thresholds; the test set judges them afterwards. Its commands
come from writers who saw no repository file (text files, one command a line, one file per request group
or out-of-domain kind). Each kept command gets a classic plan of its request, in turn over the request's
plans in a seeded order, and a full memory state of that plan drawn as the dataset draws one
(``ExampleMaker.draw_state``: the plan's assignments, the constraints, sibling plans' special cases left
out), so the expected plan is the right one for the memory.

The filter is mechanical and nothing is edited: a command is dropped when it equals a training or test
phrasing of the spec (mirrors included) or an earlier command of the sets, compared by ``command_key``.

A spec names its sets under ``data.dev_sets`` and its exam sets under ``data.exam_sets`` (files beside it, in
the plugin package): ``spec_dev_sets`` builds those with sources, development sets first, each in spec order,
``write_spec_dev_sets`` writes them, and ``dev_set_file`` and ``exam_set_file`` find a set's test file for
``read_test_file``. Exam sets are built the same way and never repeat a development command; they report a
model once, at the end, and nothing chooses on them.
"""

from __future__ import annotations

import json
import os
import random
import tempfile
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mmframework.errors import DatasetError
from mmframework.spec.mirrors import training_variations

from .batches import PlanEntry, plan_batches
from .examples import ExampleMaker

if TYPE_CHECKING:
    from mmframework.spec.models import DevSetSpec, VehicleSpec


@dataclass(frozen=True)
class DevSource:
    """The commands of one writer's file.

    Attributes:
        request: the request group the commands ask for (``dataset.requests``), e.g. ``out_of_domain``.
        label: where they come from, e.g. ``formal/cross_gate``; it also names the file's random stream.
        commands: the commands, in file order.
    """

    request: str
    label: str
    commands: tuple[str, ...]


@dataclass(frozen=True)
class DevSet:
    """Built cases (test-file JSON objects, in source and file order) and the commands the filter dropped."""

    cases: tuple[dict[str, Any], ...]
    dropped: tuple[str, ...]


def command_key(text: str) -> str:
    """What two commands are compared by: whitespace collapsed, case folded.

    The paraphraser's ``normalise_command`` collapses whitespace the same way; the confidence layer sits
    beside this one, so it is not imported.
    """
    return " ".join(text.split()).casefold()


def seen_commands(spec: VehicleSpec) -> set[str]:
    """Keys of every training phrasing (mirrors included) and test phrasing of the spec."""
    seen = {command_key(text) for texts in training_variations(spec).values() for text in texts}
    seen |= {command_key(text) for group in spec.dataset.requests.values() for text in group.test}
    return seen


def read_source(path: Path, request: str, label: str) -> DevSource:
    """One writer's file: a command per non-blank line.

    Raises:
        DatasetError: the file cannot be read.
    """
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise DatasetError(f"{path}: cannot read development commands: {exc}") from None
    return DevSource(request, label, tuple(line.strip() for line in lines if line.strip()))


def folder_sources(folder: Path, *, request: str | None = None, names: Sequence[str] | None = None) -> list[DevSource]:
    """The sources of a writer's folder, ``<name>.txt`` each, labelled ``<folder name>/<name>``.

    Args:
        folder: the folder.
        request: the request every file asks for; None takes each file's name as its request group.
        names: the files to read, in this order; None reads every ``.txt`` file in name order.
    """
    stems = list(names) if names is not None else sorted(p.stem for p in folder.glob("*.txt"))
    return [
        read_source(folder / f"{stem}.txt", stem if request is None else request, f"{folder.name}/{stem}")
        for stem in stems
    ]


def build_dev_sets(spec: VehicleSpec, sets: Sequence[Sequence[DevSource]], *, seed: int | str) -> tuple[DevSet, ...]:
    """Cases for each set of sources, filtered against the spec and against every earlier command.

    Args:
        spec: the vehicle spec: requests, plans, memory and constraints.
        sets: the sources of each output file; earlier sets' commands count as earlier commands.
        seed: the seed; each source draws from its own stream (``seed:label``).

    Raises:
        DatasetError: a source names a request with no classic plan.
    """
    maker = ExampleMaker(spec, plan_batches(spec), filtering=None)
    seen = seen_commands(spec)
    return tuple(_build(maker, sources, seen, seed) for sources in sets)


def dev_set_file(spec: VehicleSpec, name: str) -> Path:
    """The test file of the spec's development set ``name`` (``data.dev_sets``), for ``read_test_file``.

    Raises:
        DatasetError: the spec has no set of that name.
    """
    if name not in spec.data.dev_sets:
        known = ", ".join(spec.data.dev_sets) or "none"
        raise DatasetError(f"{spec.vehicle.name} has no development set {name!r} (known: {known})")
    return spec.data.dev_set_file(name)


def exam_set_file(spec: VehicleSpec, name: str) -> Path:
    """The test file of the spec's exam set ``name`` (``data.exam_sets``), for ``read_test_file``.

    Raises:
        DatasetError: the spec has no exam set of that name.
    """
    if name not in spec.data.exam_sets:
        known = ", ".join(spec.data.exam_sets) or "none"
        raise DatasetError(f"{spec.vehicle.name} has no exam set {name!r} (known: {known})")
    return spec.data.exam_set_file(name)


def _recipe(spec: VehicleSpec, section: str, name: str) -> DevSetSpec:
    return spec.data.dev_sets[name] if section == "dev_sets" else spec.data.exam_sets[name]


def _set_file(spec: VehicleSpec, section: str, name: str) -> Path:
    return spec.data.dev_set_file(name) if section == "dev_sets" else spec.data.exam_set_file(name)


def dev_sources(spec: VehicleSpec, name: str, *, section: str = "dev_sets") -> list[DevSource]:
    """The writers' sources of the spec's set ``name``: each text file, or each folder's group files.

    A folder source holds one ``<request group>.txt`` per group, read in the spec's request order (groups
    without a file are left out) or, when the set names one request, every ``.txt`` file in name order.
    Labels are ``<folder name>/<file stem>``, as ``folder_sources`` gives them.
    """
    dev_set = _recipe(spec, section, name)
    sources: list[DevSource] = []
    for i, rel in enumerate(dev_set.sources):
        path = spec.data.resolve(rel, field=f"data.{section}.{name}.sources.{i}")
        if path.is_dir():
            names = None
            if dev_set.request is None:
                names = [group for group in spec.dataset.requests if (path / f"{group}.txt").is_file()]
            sources += folder_sources(path, request=dev_set.request, names=names)
        else:
            request = dev_set.request or path.stem
            sources.append(read_source(path, request, f"{path.parent.name}/{path.stem}"))
    return sources


def spec_dev_sets(spec: VehicleSpec) -> dict[str, DevSet]:
    """Build every development and exam set of the spec that has sources: development sets first, in spec order.

    A set never keeps a command of an earlier set, built or kept as written (a set without sources).

    Raises:
        DatasetError: a source or a kept set cannot be read, or a source names a request with no classic plan.
    """
    maker = ExampleMaker(spec, plan_batches(spec), filtering=None)
    seen = seen_commands(spec)
    built: dict[str, DevSet] = {}
    for section, name, held_out in spec.data.held_out_sets():
        if not held_out.sources:
            seen |= {command_key(command) for command in _commands_of(_set_file(spec, section, name))}
            continue
        built[name] = _build(maker, dev_sources(spec, name, section=section), seen, held_out.seed)
    return built


def held_out_commands(spec: VehicleSpec) -> list[str]:
    """Every command of the spec's development and exam sets as their test files hold them, in build order."""
    files = [_set_file(spec, section, name) for section, name, _ in spec.data.held_out_sets()]
    return [command for file in files for command in _commands_of(file)]


def write_spec_dev_sets(spec: VehicleSpec) -> dict[str, DevSet]:
    """Build the spec's development and exam sets and write each one's test file."""
    built = spec_dev_sets(spec)
    files = {name: _set_file(spec, section, name) for section, name, _ in spec.data.held_out_sets()}
    for name, dev_set in built.items():
        write_cases(files[name], dev_set.cases)
    return built


def _build(maker: ExampleMaker, sources: Sequence[DevSource], seen: set[str], seed: int | str) -> DevSet:
    cases: list[dict[str, Any]] = []
    dropped: list[str] = []
    for source in sources:
        kept = []
        for command in source.commands:
            key = command_key(command)
            if key in seen:
                dropped.append(command)
                continue
            seen.add(key)
            kept.append(command)
        cases += _cases(maker, source, kept, random.Random(f"{seed}:{source.label}"))
    return DevSet(tuple(cases), tuple(dropped))


def _commands_of(path: Path) -> list[str]:
    """The commands of a test file, for the filter only (``read_test_file`` checks the cases)."""
    commands = []
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise DatasetError(f"{path}: cannot read the development set: {exc}") from None
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            case = json.loads(line)
        except json.JSONDecodeError as exc:
            raise DatasetError(f"{path}:{number}: invalid JSON: {exc.msg}") from None
        if isinstance(case, dict) and isinstance(case.get("command"), str):
            commands.append(case["command"])
    return commands


def to_jsonl(cases: Iterable[dict[str, Any]]) -> str:
    """Cases as JSON Lines, keys in test-file order."""
    return "".join(json.dumps(case, ensure_ascii=False) + "\n" for case in cases)


def write_cases(path: Path, cases: Iterable[dict[str, Any]]) -> None:
    """Write a test file atomically: a crash leaves the old file or the new one.

    Raises:
        DatasetError: the file cannot be written.
    """
    text = to_jsonl(cases)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handle, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            out.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except OSError as exc:
        raise DatasetError(f"{path}: cannot write the development set: {exc.strerror}") from None


def _cases(maker: ExampleMaker, source: DevSource, commands: Sequence[str], rng: random.Random) -> list[dict[str, Any]]:
    entries = _classic_entries(maker, source.request)
    if not entries:
        raise DatasetError(f"{source.label}: request {source.request!r} has no classic plan in dataset.plans")
    # Plans in turn over a shuffled command order: each plan of a context-dependent request gets an even
    # share of the commands, and which command gets which plan is left to the seed, not to file order.
    order = list(range(len(commands)))
    rng.shuffle(order)
    entry_of = {index: entries[turn % len(entries)] for turn, index in enumerate(order)}
    cases = []
    for index, command in enumerate(commands):
        entry = entry_of[index]
        _, state = maker.draw_state(entry, rng)
        cases.append({"command": command, "memory": state, "expected": list(entry.plan.plan)})
    return cases


def _classic_entries(maker: ExampleMaker, request: str) -> list[PlanEntry]:
    return [
        entry
        for batch in maker.batches
        for entry in batch.entries
        if entry.plan.request == request and entry.plan.prompt_type == "classic"
    ]
