"""Batches of thesis 4.3.1: one per expected output plan, each with the same number of examples."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from mmframework.spec.models import DatasetPlan, VehicleSpec


def share(count: int, fraction: float) -> int:
    """``count * fraction`` rounded half up (Python's ``round`` rounds 0.5 to even, 15 * 0.3 to 4)."""
    return math.floor(count * fraction + 0.5 + 1e-9)


@dataclass(frozen=True)
class PlanEntry:
    """A ``dataset.plans`` entry, with where it sits in the spec and the plans it competes with.

    Attributes:
        index: position in ``dataset.plans``.
        plan: the spec entry.
        siblings: entries of the same request and prompt type with another plan (they differ by memory).
        context_dependent: the entry's ``context_dependent``, or whether it has siblings.
    """

    index: int
    plan: DatasetPlan
    siblings: tuple[DatasetPlan, ...]
    context_dependent: bool

    @property
    def where(self) -> str:
        """The entry's dotted path in the spec."""
        return f"dataset.plans.{self.index}"


@dataclass(frozen=True)
class Batch:
    """The examples of one expected plan.

    Attributes:
        id: the id of the first spec entry with this plan.
        plan: the expected output tags.
        entries: the spec entries expecting this plan; examples are spread evenly over them.
        size: examples in the training batch (``examples_per_batch``, or the largest ``examples`` override).
        test_size: examples in the test batch (the largest ``test_examples`` override, else ``size * test_fraction``,
            at least 1).
        clarification_ratio: share of clarification examples.
    """

    id: str
    plan: tuple[str, ...]
    entries: tuple[PlanEntry, ...]
    size: int
    test_size: int
    clarification_ratio: float

    @property
    def context_dependent(self) -> bool:
        """Whether any entry's plan depends on memory."""
        return any(e.context_dependent for e in self.entries)


def plan_batches(spec: VehicleSpec) -> list[Batch]:
    """Group ``dataset.plans`` by expected plan, in the order plans first appear in the spec."""
    settings = spec.dataset
    groups: dict[tuple[str, ...], list[PlanEntry]] = {}
    for index, plan in enumerate(settings.plans):
        # Plans of the same request and prompt type that differ can only differ by memory; a failure or
        # repeat batch differs from the classic one by its failure context or answer instead.
        siblings = tuple(
            p
            for p in settings.plans
            if p.request == plan.request and p.prompt_type == plan.prompt_type and p.plan != plan.plan
        )
        dependent = plan.context_dependent if plan.context_dependent is not None else bool(siblings)
        groups.setdefault(tuple(plan.plan), []).append(PlanEntry(index, plan, siblings, dependent))
    batches = []
    for tags, entries in groups.items():
        first = entries[0].plan
        size = max(e.plan.examples or settings.examples_per_batch for e in entries)
        ratio = first.clarification_ratio if first.clarification_ratio is not None else settings.clarification_ratio
        given = [e.plan.test_examples for e in entries if e.plan.test_examples is not None]
        test_size = max(given) if given else max(1, share(size, settings.test_fraction))
        batches.append(Batch(first.id, tags, tuple(entries), size, test_size, ratio))
    return batches
