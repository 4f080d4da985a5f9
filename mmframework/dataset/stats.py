"""Dataset statistics and the thesis's "DATASETS GENERATED" summary (7.1)."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass
from typing import Any

from mmframework.planner.plan import Plan

from .batches import Batch
from .records import SELF_REFLECTION, Record

EXTRA_BATCH = "extra"
"""Batch id of plugin cases: ``extra`` alone, or ``extra:<batch id>`` when a batch has the same plan."""


@dataclass(frozen=True)
class BatchStats:
    """One batch: its id, plan and sizes."""

    id: str
    plan: str
    examples: int
    test_examples: int
    context_dependent: bool


@dataclass(frozen=True)
class DatasetStats:
    """Counts of a built dataset.

    Attributes:
        vehicle: the vehicle name.
        seed: the seed the dataset was built with.
        filtering: whether the keyword filter was on.
        patterns: plan text to number of plan-batch examples in train + validation (the thesis's count).
        test_patterns: plan text to number of test examples.
        prompt_types: prompt type to number of plan-batch examples in train + validation.
        test_prompt_types: prompt type to number of test examples.
        self_reflection: answer (``1.0``, ``0.5``, ``0.0``) to number of self-reflection examples.
        extra: plugin cases (``build_extra_examples``) added to train + validation.
        train: records in ``train.jsonl`` (plan, self-reflection and extra examples).
        val: records in ``val.jsonl``.
        test: records in ``test.jsonl``.
        batches: every batch, in spec order.
        sha256: ``dataset_hash`` of the three splits.
    """

    vehicle: str
    seed: int
    filtering: bool
    patterns: dict[str, int]
    test_patterns: dict[str, int]
    prompt_types: dict[str, int]
    test_prompt_types: dict[str, int]
    self_reflection: dict[str, int]
    extra: int
    train: int
    val: int
    test: int
    batches: tuple[BatchStats, ...]
    sha256: str

    @property
    def plan_examples(self) -> int:
        """Plan-batch examples in train + validation."""
        return sum(self.patterns.values())

    @property
    def unique_patterns(self) -> int:
        """Distinct expected plans."""
        return len(self.patterns)

    @property
    def average_per_pattern(self) -> float:
        """Mean plan-batch examples per plan."""
        return self.plan_examples / self.unique_patterns if self.patterns else 0.0

    @property
    def max_per_pattern(self) -> int:
        """Largest plan-batch count of a plan."""
        return max(self.patterns.values(), default=0)

    def to_dict(self) -> dict[str, Any]:
        """The JSON form written to ``stats.json``."""
        data = asdict(self)
        data["batches"] = [asdict(b) for b in self.batches]
        data.update(
            plan_examples=self.plan_examples,
            unique_patterns=self.unique_patterns,
            average_per_pattern=round(self.average_per_pattern, 2),
            max_per_pattern=self.max_per_pattern,
        )
        return data


def collect_stats(
    *,
    vehicle: str,
    seed: int,
    filtering: bool,
    batches: Sequence[Batch],
    train: Sequence[Record],
    val: Sequence[Record],
    test: Sequence[Record],
    sha256: str,
) -> DatasetStats:
    """Count the records of a built dataset."""
    pool = [*train, *val]
    planned = [r for r in pool if r.prompt_type != SELF_REFLECTION and not is_extra(r)]
    return DatasetStats(
        vehicle=vehicle,
        seed=seed,
        filtering=filtering,
        patterns=_sorted_counts(r.target for r in planned),
        test_patterns=_sorted_counts(r.target for r in test),
        prompt_types=_sorted_counts(r.prompt_type for r in planned),
        test_prompt_types=_sorted_counts(r.prompt_type for r in test),
        self_reflection=_sorted_counts(r.target for r in pool if r.prompt_type == SELF_REFLECTION),
        extra=sum(1 for r in pool if is_extra(r)),
        train=len(train),
        val=len(val),
        test=len(test),
        batches=tuple(BatchStats(b.id, ", ".join(b.plan), b.size, b.test_size, b.context_dependent) for b in batches),
        sha256=sha256,
    )


def is_extra(record: Record) -> bool:
    """True for a plugin case (``build_extra_examples``)."""
    return record.batch_id == EXTRA_BATCH or record.batch_id.startswith(EXTRA_BATCH + ":")


def _sorted_counts(items: Iterable[str]) -> dict[str, int]:
    counts = Counter(items)
    return {key: counts[key] for key in sorted(counts)}


def format_summary(stats: DatasetStats) -> str:
    """The summary printed by ``mmf build-dataset``, in the thesis's "DATASETS GENERATED" form."""
    filter_state = "on" if stats.filtering else "off"
    lines = [
        f"DATASETS GENERATED ({stats.vehicle}, seed {stats.seed}, keyword filter {filter_state})",
        "",
        "TRAINING DATASET",
        f"- Total examples: {stats.plan_examples}",
        f"- Unique output patterns: {stats.unique_patterns}",
        f"- Average examples per pattern: {stats.average_per_pattern:.1f}",
        f"- Max examples per pattern: {stats.max_per_pattern}",
        f"- Prompt types: {_counts_text(stats.prompt_types)}",
        "",
        "TRAINING EXAMPLES PER PATTERN",
        *(f"- {Plan.parse(plan).label()}: {count}" for plan, count in stats.patterns.items()),
        "",
        "SELF-REFLECTION EXAMPLES",
        f"- Total examples: {sum(stats.self_reflection.values())} "
        f"({_counts_text(dict(sorted(stats.self_reflection.items(), reverse=True)))})",
    ]
    if stats.extra:
        lines += ["", "PLUGIN EXAMPLES", f"- Total examples: {stats.extra}"]
    lines += [
        "",
        "SPLIT (shuffled)",
        f"- Training: {stats.train}",
        f"- Validation: {stats.val}",
        "",
        "TEST DATASET (harder test variations)",
        f"- Total examples: {stats.test}",
        f"- Unique output patterns: {len(stats.test_patterns)}",
        f"- Prompt types: {_counts_text(stats.test_prompt_types)}",
    ]
    return "\n".join(lines)


def _counts_text(counts: dict[str, int]) -> str:
    return ", ".join(f"{key} {value}" for key, value in counts.items()) or "none"
