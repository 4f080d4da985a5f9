"""Pure metrics of an evaluation run: summary statistics, per-batch accuracy, confusion, context split.

No torch, no numpy beyond what the statistics need: the report and its tests use these directly.
"""

from __future__ import annotations

import statistics
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import cached_property

from mmframework.planner.plan import Plan


def token_accuracy(predicted: str, target: str) -> float:
    """Share of word positions where prediction and target agree (the planner's training metric)."""
    from mmframework.planner.text_prep import token_accuracy as planner_token_accuracy

    return planner_token_accuracy(predicted, target)


@dataclass(frozen=True)
class Stats:
    """Mean, median, population standard deviation, min and max of some values."""

    count: int
    mean: float
    median: float
    std: float
    min: float
    max: float


def summary_stats(values: Sequence[float]) -> Stats | None:
    """``Stats`` of ``values``; None when there are none."""
    if not values:
        return None
    return Stats(
        len(values),
        statistics.fmean(values),
        statistics.median(values),
        statistics.pstdev(values),
        min(values),
        max(values),
    )


@dataclass(frozen=True)
class ExampleResult:
    """One evaluated example.

    Attributes:
        batch_id: Dataset batch (examples sharing one expected plan).
        prompt_type: Prompt kind of the example.
        command: The operator's command.
        context_dependent: Whether the right plan depends on the mission memory.
        target: The expected plan.
        predicted: The plan of the main run (the spec's decoding unless overridden); scored and reported.
        constrained_plan: The plan with constrained decoding; None when that pass was not run.
        unconstrained_plan: The plan with the constraint off; None when that pass was not run.
        loss: Teacher-forced loss of the target; None when the backend cannot score.
        oc: Observed Consistency (percent); None without confidence.
        src: Self-reflection Certainty (percent); None without confidence.
        cs: Confidence score (percent); None without confidence.
        similarity: Nearest-neighbour similarity of the command to the training commands; None without
            a novelty index.
        decision: The manager's decision on the plan (``execute``, ``clarify``, ``skip``); None until decided.
        decision_reasons: The reason codes of the decision.
        decision_score: The decision score (CS or the fitted probability, percent); None without confidence.
    """

    batch_id: str
    prompt_type: str
    command: str
    context_dependent: bool
    target: str
    predicted: str
    constrained_plan: str | None = None
    unconstrained_plan: str | None = None
    loss: float | None = None
    oc: float | None = None
    src: float | None = None
    cs: float | None = None
    similarity: float | None = None
    decision: str | None = None
    decision_reasons: tuple[str, ...] = ()
    decision_score: float | None = None

    @cached_property
    def plan(self) -> Plan:
        """The predicted plan (the record keeps its text, as the report's JSON does)."""
        return Plan.parse(self.predicted)

    @cached_property
    def target_plan(self) -> Plan:
        """The expected plan."""
        return Plan.parse(self.target)

    @property
    def correct(self) -> bool:
        """The predicted plan is the target plan, tag for tag (sequence accuracy 1)."""
        return self.plan == self.target_plan

    @property
    def token_accuracy(self) -> float:
        """Token accuracy of the prediction."""
        return token_accuracy(self.predicted, self.target)


@dataclass(frozen=True)
class BatchAccuracy:
    """Accuracy of one batch and what its wrong answers were.

    Attributes:
        batch_id: The batch.
        target: Its expected plan.
        count: Examples.
        correct: Exactly right examples.
        context_dependent: Whether the batch's plan depends on memory.
        wrong_answers: Predicted plan of the wrong examples -> count, most frequent first.
    """

    batch_id: str
    target: str
    count: int
    correct: int
    context_dependent: bool
    wrong_answers: dict[str, int] = field(default_factory=dict)

    @property
    def accuracy(self) -> float:
        """Share of exactly right examples."""
        return self.correct / self.count if self.count else 0.0


def batch_accuracy(results: Sequence[ExampleResult]) -> list[BatchAccuracy]:
    """Per-batch accuracy in first-seen batch order."""
    groups: dict[str, list[ExampleResult]] = {}
    for r in results:
        groups.setdefault(r.batch_id, []).append(r)
    out = []
    for batch_id, items in groups.items():
        wrong = Counter(r.predicted for r in items if not r.correct)
        targets = Counter(r.target for r in items)
        out.append(
            BatchAccuracy(
                batch_id,
                targets.most_common(1)[0][0],
                len(items),
                sum(r.correct for r in items),
                any(r.context_dependent for r in items),
                dict(wrong.most_common()),
            )
        )
    return out


@dataclass(frozen=True)
class Confusion:
    """Expected plan x predicted plan counts.

    Attributes:
        expected: Expected plans, in first-seen order.
        predicted: Predicted plans, expected ones first then the others in first-seen order.
        counts: ``(expected, predicted)`` -> count; pairs that never happen are absent.
    """

    expected: list[str]
    predicted: list[str]
    counts: dict[tuple[str, str], int]

    def count(self, expected: str, predicted: str) -> int:
        """How often ``expected`` was answered with ``predicted``."""
        return self.counts.get((expected, predicted), 0)


def confusion(results: Sequence[ExampleResult]) -> Confusion:
    """The confusion table of expected vs predicted plans."""
    pairs = [(r.target_plan.text, r.plan.text) for r in results]  # plans as their canonical text
    expected = list(dict.fromkeys(e for e, _ in pairs))
    seen = {p for _, p in pairs}
    predicted = [p for p in dict.fromkeys([*expected, *(p for _, p in pairs)]) if p in seen]
    counts = Counter(pairs)
    return Confusion(expected, predicted, dict(counts))


@dataclass(frozen=True)
class SplitAccuracy:
    """Accuracy of a subset of examples."""

    count: int
    correct: int

    @property
    def accuracy(self) -> float | None:
        """Share right, None when the subset is empty."""
        return self.correct / self.count if self.count else None


def context_split(results: Sequence[ExampleResult]) -> dict[str, SplitAccuracy]:
    """Accuracy of context-dependent and context-free requests (keys ``context_dependent``, ``context_free``)."""
    dep = [r for r in results if r.context_dependent]
    free = [r for r in results if not r.context_dependent]
    return {
        "context_dependent": SplitAccuracy(len(dep), sum(r.correct for r in dep)),
        "context_free": SplitAccuracy(len(free), sum(r.correct for r in free)),
    }


def prompt_type_split(results: Sequence[ExampleResult]) -> dict[str, SplitAccuracy]:
    """Accuracy per prompt type, in first-seen order."""
    kinds = list(dict.fromkeys(r.prompt_type for r in results))
    return {
        k: SplitAccuracy(
            sum(r.prompt_type == k for r in results), sum(r.correct for r in results if r.prompt_type == k)
        )
        for k in kinds
    }


@dataclass(frozen=True)
class InventedTags:
    """Invented tags with the constraint on and off.

    Attributes:
        constrained: Invented tag occurrences with constrained decoding; None when not run.
        unconstrained: Invented tag occurrences with free decoding; None when not run.
        examples: Invented tag -> occurrences, over both runs.
        unconstrained_accuracy: Sequence accuracy of free decoding; None when not run.
    """

    constrained: int | None
    unconstrained: int | None
    examples: dict[str, int]
    unconstrained_accuracy: float | None


def count_invented(results: Sequence[ExampleResult], known: Iterable[str]) -> InventedTags:
    """Count tags outside ``known`` in the constrained and the unconstrained plans."""
    declared = list(known)
    seen: Counter[str] = Counter()

    def count(plans: list[str | None]) -> int | None:
        if any(p is None for p in plans) or not plans:
            return None
        total = 0
        for plan in plans:
            tags = Plan.parse(plan or "").unknown(declared)
            total += len(tags)
            seen.update(tags)
        return total

    constrained = count([r.constrained_plan for r in results])
    unconstrained = count([r.unconstrained_plan for r in results])
    accuracy = None
    if unconstrained is not None:
        accuracy = sum(Plan.parse(r.unconstrained_plan or "") == r.target_plan for r in results) / len(results)
    return InventedTags(constrained, unconstrained, dict(seen.most_common()), accuracy)


__all__ = [
    "BatchAccuracy",
    "Confusion",
    "ExampleResult",
    "InventedTags",
    "SplitAccuracy",
    "Stats",
    "batch_accuracy",
    "confusion",
    "context_split",
    "count_invented",
    "prompt_type_split",
    "summary_stats",
    "token_accuracy",
]
