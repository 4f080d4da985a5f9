"""Writers' training phrasings: read from their folders, filtered against everything held out, written as data.

Many writers, each given a brief of one style and no repository file, write phrasings for every request group
and requests the vehicle must refuse (``data.phrasings.sources``: ``<group>.txt`` files and an ``ood/`` folder).
The filter is mechanical, in source order, and drops a phrasing that:

- equals a train or test variation of the spec, a development or exam command, or an earlier phrasing
  (whitespace collapsed, case folded);
- belongs to a request whose plans depend on memory but names no keyword of a field they depend on (the prompt
  would not show what decides the plan);
- or, with any of its mirror images (``dataset.mirrors``), lies at embedding similarity ``near_duplicate`` or
  more to a held-out command: a test variation, a development or an exam command.

What is kept goes to ``data.phrasings.file``, a dataset file with one ``phrasings`` mapping that the spec merges
(``dataset.phrasings``); the dropped phrasings and why are returned for the build script to print.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt
import yaml

from mmframework.errors import DatasetError
from mmframework.fileio import write_text_atomic
from mmframework.memory import selected_fields
from mmframework.spec.mirrors import mirror_images

from .devsets import DevSource, command_key, folder_sources, held_out_commands

if TYPE_CHECKING:
    from mmframework.spec.models import VehicleSpec

Embed = Callable[[Sequence[str]], npt.NDArray[np.float32]]

HEADER = """\
# Built by `benchmarks/build_phrasings.py` from the writers' folders that `data.phrasings.sources` names
# (mmframework.dataset.phrasings): every phrasing equal or near (embedding similarity >= {limit}) to a test,
# development or exam command is left out. Do not edit: change the writers' files and rebuild.
"""


@dataclass(frozen=True)
class Dropped:
    """A writer's phrasing the filter left out: where it came from, the phrasing, and why."""

    label: str
    command: str
    reason: str


@dataclass(frozen=True)
class Phrasings:
    """The kept phrasings by request group (source order), and the dropped ones."""

    kept: dict[str, tuple[str, ...]]
    dropped: tuple[Dropped, ...]

    @property
    def count(self) -> int:
        """Kept phrasings over all groups."""
        return sum(len(v) for v in self.kept.values())


def deciding_fields(spec: VehicleSpec, request: str) -> set[str]:
    """Memory fields the plans of ``request`` are told apart by (empty when it has one plan)."""
    plans = [p for p in spec.dataset.plans if p.request == request and p.prompt_type == "classic"]
    if len({tuple(p.plan) for p in plans}) < 2:
        return set()
    return {field for p in plans for state in p.memory for field in state}


def writer_sources(spec: VehicleSpec) -> list[DevSource]:
    """Every writer's files, in source order: group files in the spec's request order, then ``ood/`` files.

    Raises:
        DatasetError: the spec names no phrasing sources, or a file cannot be read.
    """
    recipe = spec.data.phrasings
    if recipe is None:
        raise DatasetError(f"{spec.vehicle.name} names no writers' phrasings (data.phrasings)")
    sources: list[DevSource] = []
    for i, rel in enumerate(recipe.sources):
        folder = spec.data.resolve(rel, field=f"data.phrasings.sources.{i}")
        groups = [g for g in spec.dataset.requests if (folder / f"{g}.txt").is_file()]
        unknown = sorted(p.stem for p in folder.glob("*.txt") if p.stem not in spec.dataset.requests)
        if unknown:
            raise DatasetError(f"{folder}: {unknown[0]}.txt names no request group of {spec.vehicle.name}")
        sources += folder_sources(folder, names=groups)
        if (folder / "ood").is_dir():
            ood = folder_sources(folder / "ood", request=recipe.out_of_domain)
            sources += [DevSource(s.request, f"{folder.name}/{s.label}", s.commands) for s in ood]
    return sources


def build_phrasings(spec: VehicleSpec, *, embed: Embed | None = None) -> Phrasings:
    """Filter the writers' phrasings of ``spec`` (see the module docstring).

    Args:
        spec: the vehicle spec; its own ``dataset.phrasings`` are ignored (they are what this rebuilds).
        embed: sentence embeddings, L2-normalised rows; default the packaged MiniLM of the novelty check.

    Raises:
        DatasetError: no sources, an unreadable file, or a held-out set that cannot be read.
    """
    every = writer_sources(spec)  # raises without a recipe
    recipe = spec.data.phrasings
    assert recipe is not None
    wanted = set(spec.dataset.requests if recipe.requests is None else recipe.requests)
    sources = [s for s in every if s.request in wanted]
    own = {command_key(t) for g in spec.dataset.requests.values() for t in g.train}
    tests = [t for g in spec.dataset.requests.values() for t in g.test]
    held_out = [*tests, *held_out_commands(spec)]
    held_keys = {command_key(t) for t in held_out}
    kept: dict[str, list[str]] = {}
    dropped: list[Dropped] = []
    candidates: list[tuple[DevSource, str]] = []
    seen: set[str] = set()
    for source in sources:
        deciding = deciding_fields(spec, source.request)
        for command in source.commands:
            key = command_key(command)
            reason = None
            if key in held_keys:
                reason = "equals a held-out command"
            elif key in own:
                reason = "equals a train variation"
            elif key in seen:
                reason = "repeats an earlier phrasing"
            elif missing := deciding - set(selected_fields(spec, command)):
                reason = f"names no keyword of {', '.join(sorted(missing))}"
            seen.add(key)
            if reason is None:
                candidates.append((source, command))
            else:
                dropped.append(Dropped(source.label, command, reason))
    near = _near_held_out(spec, candidates, held_out, recipe.near_duplicate, embed)
    for (source, command), closest in zip(candidates, near, strict=True):
        if closest is None:
            kept.setdefault(source.request, []).append(command)
        else:
            dropped.append(Dropped(source.label, command, f"near the held-out command {closest!r}"))
    order = [g for g in spec.dataset.requests if recipe.requests is None or g in recipe.requests]
    return Phrasings({g: tuple(kept[g]) for g in order if g in kept}, tuple(dropped))


def _near_held_out(
    spec: VehicleSpec,
    candidates: Sequence[tuple[DevSource, str]],
    held_out: Sequence[str],
    limit: float,
    embed: Embed | None,
) -> list[str | None]:
    """For each candidate, the held-out command it or a mirror image of it is near to, or None."""
    if not candidates or not held_out:
        return [None] * len(candidates)
    if embed is None:
        from mmframework.confidence.novelty import embed_commands

        embed = embed_commands
    texts: list[str] = []
    owner: list[int] = []
    for i, (source, command) in enumerate(candidates):
        for text in [command, *(t for _, t in mirror_images(spec, source.request, command))]:
            texts.append(text)
            owner.append(i)
    similarity = embed(texts) @ embed(list(held_out)).T
    best = similarity.argmax(axis=1)
    found: list[str | None] = [None] * len(candidates)
    for row, i in enumerate(owner):
        if found[i] is None and similarity[row, best[row]] >= limit:
            found[i] = held_out[int(best[row])]
    return found


def write_phrasings(spec: VehicleSpec, phrasings: Phrasings) -> Path:
    """Write the kept phrasings to ``data.phrasings.file`` (atomic), as a dataset file the spec merges.

    Raises:
        DatasetError: the spec names no phrasing sources, or the file cannot be written.
    """
    recipe = spec.data.phrasings
    if recipe is None:
        raise DatasetError(f"{spec.vehicle.name} names no writers' phrasings (data.phrasings)")
    path = spec.data.resolve(recipe.file, field="data.phrasings.file")
    body = yaml.safe_dump(
        {"phrasings": {g: list(v) for g, v in phrasings.kept.items()}},
        allow_unicode=True,
        sort_keys=False,
        width=1000,
    )
    try:
        write_text_atomic(path, HEADER.format(limit=recipe.near_duplicate) + body)
    except OSError as exc:
        raise DatasetError(f"{path}: cannot write the phrasings: {exc.strerror}") from None
    return path


__all__ = ["Dropped", "Phrasings", "build_phrasings", "deciding_fields", "write_phrasings", "writer_sources"]
