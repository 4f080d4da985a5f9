"""How well confidence scores predict a correct plan: AUROC, calibration error, threshold sweep.

Pure numpy, no torch: the evaluation report and its tests use these directly. Scores are
percentages (0-100); a plan is *accepted* when its score is at least the threshold, as
``confidence.decision.decide`` accepts it.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

SCORE_NAMES = ("cs", "oc", "src")
DEFAULT_THRESHOLDS: tuple[float, ...] = tuple(float(t) for t in range(0, 101, 5))


def _arrays(scores: Sequence[float], labels: Sequence[bool]) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.bool_]]:
    s = np.asarray(scores, dtype=np.float64)
    y = np.asarray(labels, dtype=bool)
    if s.shape != y.shape or s.ndim != 1:
        msg = f"scores and labels must be 1-D and the same length, got {s.shape} and {y.shape}"
        raise ValueError(msg)
    return s, y


def average_ranks(values: Sequence[float] | npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """1-based ranks of ``values``; tied values share the mean of the ranks they span."""
    v = np.asarray(values, dtype=np.float64)
    order = np.argsort(v, kind="mergesort")
    sorted_v = v[order]
    ranks = np.empty(len(v), dtype=np.float64)
    start = 0
    while start < len(v):
        end = start
        while end + 1 < len(v) and sorted_v[end + 1] == sorted_v[start]:
            end += 1
        ranks[order[start : end + 1]] = (start + end) / 2.0 + 1.0
        start = end + 1
    return ranks


def auroc(scores: Sequence[float], labels: Sequence[bool]) -> float | None:
    """Area under the ROC curve of ``scores`` as a predictor of ``labels`` (True = correct plan).

    Computed as the Mann-Whitney statistic: the probability that a random correct example scores
    higher than a random incorrect one, ties counting one half.

    Returns:
        AUROC in ``[0, 1]``, or None when all labels are equal (the area is undefined).
    """
    s, y = _arrays(scores, labels)
    n_pos = int(y.sum())
    n_neg = len(y) - n_pos
    if n_pos == 0 or n_neg == 0:
        return None
    ranks = average_ranks(s)
    return float((ranks[y].sum() - n_pos * (n_pos + 1) / 2.0) / (n_pos * n_neg))


@dataclass(frozen=True)
class ReliabilityBin:
    """One equal-width confidence bin: its bounds, size, mean confidence and accuracy (0-1)."""

    low: float
    high: float
    count: int
    mean_confidence: float
    accuracy: float


def reliability_bins(scores: Sequence[float], labels: Sequence[bool], bins: int = 10) -> list[ReliabilityBin]:
    """Equal-width bins over ``[0, 100]``; the last bin includes 100. Empty bins are left out."""
    s, y = _arrays(scores, labels)
    if bins < 1:
        msg = f"bins must be at least 1, got {bins}"
        raise ValueError(msg)
    conf = np.clip(s / 100.0, 0.0, 1.0)
    index = np.minimum((conf * bins).astype(int), bins - 1)
    out = []
    for b in range(bins):
        mask = index == b
        if mask.any():
            out.append(
                ReliabilityBin(
                    b / bins, (b + 1) / bins, int(mask.sum()), float(conf[mask].mean()), float(y[mask].mean())
                )
            )
    return out


def expected_calibration_error(scores: Sequence[float], labels: Sequence[bool], bins: int = 10) -> float:
    """Expected calibration error of scores read as probabilities of a correct plan (0-1 scale).

    ``ECE = sum_b |B_b|/n * |accuracy(B_b) - mean_confidence(B_b)|`` over equal-width bins; 0.0 for
    no examples.
    """
    total = len(scores)
    if total == 0:
        return 0.0
    return float(
        sum(b.count / total * abs(b.accuracy - b.mean_confidence) for b in reliability_bins(scores, labels, bins))
    )


@dataclass(frozen=True)
class SweepPoint:
    """What one threshold does.

    Attributes:
        threshold: Plans scoring at least this are accepted.
        clarification_rate: Share of all examples sent to clarification.
        accepted: Number of accepted plans.
        accepted_error_rate: Share of accepted plans that are wrong (0.0 when none is accepted).
    """

    threshold: float
    clarification_rate: float
    accepted: int
    accepted_error_rate: float


def sweep_point(scores: Sequence[float], labels: Sequence[bool], threshold: float) -> SweepPoint:
    """The clarification rate and accepted-plan error at one threshold."""
    s, y = _arrays(scores, labels)
    accepted = s >= threshold
    n_acc = int(accepted.sum())
    wrong = int((accepted & ~y).sum())
    rate = 1.0 - n_acc / len(s) if len(s) else 0.0
    return SweepPoint(float(threshold), rate, n_acc, wrong / n_acc if n_acc else 0.0)


def threshold_sweep(
    scores: Sequence[float], labels: Sequence[bool], thresholds: Iterable[float] = DEFAULT_THRESHOLDS
) -> list[SweepPoint]:
    """``sweep_point`` at every threshold, in the given order."""
    return [sweep_point(scores, labels, t) for t in thresholds]


@dataclass(frozen=True)
class SuggestedThreshold:
    """The lowest threshold whose accepted plans are wrong at most ``target_error`` of the time.

    Attributes:
        target_error: The error rate the user accepts among accepted plans.
        threshold: The suggested threshold; above every score when only asking always meets the target.
        clarification_rate: Share of examples it sends to clarification.
        accepted_error_rate: Error rate among the plans it accepts.
        asks_always: True when no threshold short of clarifying everything meets the target.
    """

    target_error: float
    threshold: float
    clarification_rate: float
    accepted_error_rate: float
    asks_always: bool


def suggest_threshold(scores: Sequence[float], labels: Sequence[bool], target_error: float) -> SuggestedThreshold:
    """The threshold that asks for clarification least often while meeting ``target_error``.

    Only the distinct scores matter (a plan is accepted when its score is at least the
    threshold), so each is tried from the lowest up; the first that meets the target wins.

    Raises:
        ValueError: If ``target_error`` is outside ``[0, 1]`` or there are no examples.
    """
    if not 0.0 <= target_error <= 1.0:
        msg = f"target error must be in [0, 1], got {target_error}"
        raise ValueError(msg)
    s, y = _arrays(scores, labels)
    if len(s) == 0:
        msg = "cannot suggest a threshold without examples"
        raise ValueError(msg)
    for candidate in np.unique(s):
        point = sweep_point(s.tolist(), y.tolist(), float(candidate))
        if point.accepted_error_rate <= target_error + 1e-12:
            return SuggestedThreshold(
                target_error, float(candidate), point.clarification_rate, point.accepted_error_rate, asks_always=False
            )
    # Every accepting threshold misses the target: only one above every score (clarify all) meets it.
    return SuggestedThreshold(target_error, float(s.max()) + 1.0, 1.0, 0.0, asks_always=True)


@dataclass(frozen=True)
class ScoredExample:
    """One evaluated example: whether its plan was right, and its three scores (percent)."""

    batch_id: str
    correct: bool
    oc: float
    src: float
    cs: float


@dataclass(frozen=True)
class GroupSummary:
    """Accuracy and mean scores of a group of examples (a batch, or all of them).

    ``mean_correct``/``mean_incorrect`` map ``"oc"``, ``"src"``, ``"cs"`` to a mean score, or
    None when the group has no such example.
    """

    name: str
    count: int
    share_correct: float
    mean_all: dict[str, float | None]
    mean_correct: dict[str, float | None]
    mean_incorrect: dict[str, float | None]


def _means(examples: Sequence[ScoredExample]) -> dict[str, float | None]:
    if not examples:
        return dict.fromkeys(SCORE_NAMES)
    return {name: float(np.mean([getattr(e, name) for e in examples])) for name in SCORE_NAMES}


def summarise_group(name: str, examples: Sequence[ScoredExample]) -> GroupSummary:
    """Share correct and mean OC/SRC/CS overall, for correct and for incorrect examples."""
    right = [e for e in examples if e.correct]
    wrong = [e for e in examples if not e.correct]
    share = len(right) / len(examples) if examples else 0.0
    return GroupSummary(name, len(examples), share, _means(examples), _means(right), _means(wrong))


@dataclass(frozen=True)
class CalibrationReport:
    """The confidence part of the evaluation report."""

    overall: GroupSummary
    batches: list[GroupSummary]
    auroc: dict[str, float | None]
    ece: dict[str, float]
    reliability: list[ReliabilityBin]
    sweep: list[SweepPoint]
    suggested: SuggestedThreshold | None
    threshold: float
    at_threshold: SweepPoint | None
    cs_gap: float | None = field(default=None)

    def as_dict(self) -> dict[str, Any]:
        """A JSON-ready dictionary."""
        return asdict(self)


def calibration_report(
    examples: Sequence[ScoredExample],
    *,
    threshold: float = 50.0,
    target_error: float = 0.05,
    thresholds: Iterable[float] = DEFAULT_THRESHOLDS,
    bins: int = 10,
) -> CalibrationReport:
    """Summaries per batch and overall, AUROC and ECE of each score, the sweep and a suggested threshold.

    Args:
        examples: Scored examples.
        threshold: The spec's current threshold, reported on its own.
        target_error: Accepted-plan error rate the suggested threshold must meet.
        thresholds: Thresholds of the sweep.
        bins: Bins of the calibration error and reliability diagram.
    """
    labels = [e.correct for e in examples]
    by_batch: dict[str, list[ScoredExample]] = {}
    for e in examples:
        by_batch.setdefault(e.batch_id, []).append(e)
    overall = summarise_group("overall", examples)
    cs = [e.cs for e in examples]
    aurocs = {name: auroc([getattr(e, name) for e in examples], labels) if examples else None for name in SCORE_NAMES}
    eces = {
        name: expected_calibration_error([getattr(e, name) for e in examples], labels, bins) for name in SCORE_NAMES
    }
    gap = None
    if overall.mean_correct["cs"] is not None and overall.mean_incorrect["cs"] is not None:
        gap = overall.mean_correct["cs"] - overall.mean_incorrect["cs"]
    return CalibrationReport(
        overall=overall,
        batches=[summarise_group(b, items) for b, items in by_batch.items()],
        auroc=aurocs,
        ece=eces,
        reliability=reliability_bins(cs, labels, bins) if examples else [],
        sweep=threshold_sweep(cs, labels, thresholds) if examples else [],
        suggested=suggest_threshold(cs, labels, target_error) if examples else None,
        threshold=threshold,
        at_threshold=sweep_point(cs, labels, threshold) if examples else None,
        cs_gap=gap,
    )


__all__ = [
    "CalibrationReport",
    "GroupSummary",
    "ReliabilityBin",
    "ScoredExample",
    "SuggestedThreshold",
    "SweepPoint",
    "auroc",
    "average_ranks",
    "calibration_report",
    "expected_calibration_error",
    "reliability_bins",
    "suggest_threshold",
    "summarise_group",
    "sweep_point",
    "threshold_sweep",
]
