"""``build_dataset``: the whole train / validation / test set of a vehicle, deterministic for a seed."""

from __future__ import annotations

import hashlib
import random
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from mmframework.catalogue import as_vehicle
from mmframework.memory import MissionMemory
from mmframework.prompts import plan_text

from .batches import Batch, plan_batches, share
from .examples import ExampleMaker
from .records import Record, to_jsonl
from .stats import EXTRA_BATCH, DatasetStats, collect_stats
from .testfile import case_to_prompt, known_tags, parse_case

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.spec.models import VehicleSpec

SPLITS = ("train", "val", "test")


@dataclass(frozen=True)
class Dataset:
    """A built dataset.

    Attributes:
        train: training records (plan, self-reflection and plugin examples, shuffled).
        val: validation records (the other share of the same shuffled pool).
        test: test records, from the harder test variations, in batch order.
        stats: counts and the content hash.
    """

    train: tuple[Record, ...]
    val: tuple[Record, ...]
    test: tuple[Record, ...]
    stats: DatasetStats

    def split(self, name: str) -> tuple[Record, ...]:
        """The records of ``train``, ``val`` or ``test``."""
        if name not in SPLITS:
            msg = f"unknown split {name!r} (known: {', '.join(SPLITS)})"
            raise ValueError(msg)
        records: tuple[Record, ...] = getattr(self, name)
        return records


def build_dataset(vehicle: Vehicle | VehicleSpec, *, seed: int | None = None, filtering: bool | None = None) -> Dataset:
    """Build the dataset of thesis 4.3.1 from ``spec.dataset``.

    One batch per expected plan, each of ``examples_per_batch`` examples (or the plan's ``examples``),
    ``clarification_ratio`` of them clarification prompts; ``self_reflection_per_batch`` self-reflection
    examples per batch; the plugins' ``build_extra_examples`` cases; all shuffled and split
    ``validation_fraction`` into validation. The test set has ``test_fraction`` of each batch, from the
    test variations, with the same ratios.

    Args:
        vehicle: the vehicle: its spec, context hook, operations and extra examples (a bare spec: no plugin).
        seed: the seed; None uses ``spec.dataset.seed``. The same spec and seed give the same records.
        filtering: override of ``spec.keyword_filters.enabled`` (the thesis's "keyword filter off" run).

    Raises:
        DatasetError: an assignment no memory state satisfies, a bad constraint, a bad plugin case.
        SpecError: a template that does not render.
    """
    vehicle = as_vehicle(vehicle)
    spec = vehicle.spec
    seed = spec.dataset.seed if seed is None else seed
    enabled = spec.keyword_filters.enabled if filtering is None else filtering
    batches = plan_batches(spec)
    maker = ExampleMaker(vehicle, batches, filtering=enabled)
    planned: list[Record] = []
    reflections: list[Record] = []
    test: list[Record] = []
    for batch in batches:
        planned += maker.batch_records(batch, "train", _stream(seed, batch.id, "train"))
        reflections += maker.reflection_records(batch, _stream(seed, batch.id, "self_reflection"))
        test += maker.batch_records(batch, "test", _stream(seed, batch.id, "test"))
    pool = planned + reflections + _plugin_records(vehicle, seed, batches, enabled)
    _stream(seed, "split").shuffle(pool)
    n_val = share(len(pool), spec.dataset.validation_fraction)
    val, train = tuple(pool[:n_val]), tuple(pool[n_val:])
    digest = _hash(train, val, tuple(test))
    stats = collect_stats(
        vehicle=spec.vehicle.name,
        seed=seed,
        filtering=enabled,
        batches=batches,
        train=train,
        val=val,
        test=test,
        sha256=digest,
    )
    return Dataset(train, val, tuple(test), stats)


def dataset_hash(dataset: Dataset) -> str:
    """sha256 of the canonical JSONL of the three splits: a cache key for trained models."""
    return _hash(dataset.train, dataset.val, dataset.test)


def _hash(train: Sequence[Record], val: Sequence[Record], test: Sequence[Record]) -> str:
    digest = hashlib.sha256()
    for name, records in zip(SPLITS, (train, val, test), strict=True):
        digest.update(f"{name}.jsonl\n".encode())
        digest.update(to_jsonl(records).encode("utf-8"))
    return digest.hexdigest()


def _stream(seed: int, *parts: str) -> random.Random:
    # One stream per batch and split: adding a plan leaves the other batches' examples unchanged.
    # String seeds are hashed with sha512 by random.seed, so they do not depend on PYTHONHASHSEED.
    return random.Random(":".join([str(seed), *parts]))


def _plugin_records(vehicle: Vehicle, seed: int, batches: Sequence[Batch], filtering: bool) -> list[Record]:
    spec = vehicle.spec
    by_plan = {b.plan: b for b in batches}
    tags = known_tags(vehicle)
    records = []
    for i, data in enumerate(vehicle.build_extra_examples(seed)):
        case = parse_case(data, spec, where=f"build_extra_examples: case {i}", tags=tags)
        batch = by_plan.get(case.expected)
        records.append(
            Record(
                prompt=case_to_prompt(vehicle, case, filtering=filtering),
                target=plan_text(case.expected),
                prompt_type=case.prompt_type,
                batch_id=f"{EXTRA_BATCH}:{batch.id}" if batch is not None else EXTRA_BATCH,
                command=case.command,
                memory=MissionMemory(spec, case.memory).as_dict(),
                context_dependent=batch.context_dependent if batch is not None else False,
                previous_response=case.previous_response,
                clarification=case.clarification,
                failure=case.failure,
                repeat=case.repeat,
            )
        )
    return records
