"""The manager's decision on every evaluated plan, and what the decisions add up to.

Each example is decided by ``confidence.decision.decide``, the function the manager calls, so the
report counts what a session would do. Pure: no torch.
"""

from __future__ import annotations

import dataclasses
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from mmframework.confidence.calibration import DEFAULT_THRESHOLDS, auroc
from mmframework.confidence.decision import Decision, DecisionPolicy, decide
from mmframework.evaluation.metrics import ExampleResult


def decide_example(result: ExampleResult, policy: DecisionPolicy, known_tags: Iterable[str]) -> Decision:
    """The decision the manager would take on this example's plan."""
    plan = result.plan
    return decide(
        plan.tags, plan.unknown(known_tags), policy, oc=result.oc, src=result.src, similarity=result.similarity
    )


def with_decision(result: ExampleResult, policy: DecisionPolicy, known_tags: Iterable[str]) -> ExampleResult:
    """``result`` with its decision, reason codes and decision score filled in."""
    d = decide_example(result, policy, known_tags)
    return dataclasses.replace(
        result, decision=d.action, decision_reasons=tuple(r.code for r in d.reasons), decision_score=d.score
    )


def is_out_of_domain(result: ExampleResult, skip_tag: str) -> bool:
    """The expected plan is only the skip tag: the request is one the vehicle cannot serve."""
    tags = result.target_plan.tags
    return bool(tags) and all(t == skip_tag for t in tags)


@dataclass(frozen=True)
class CoveragePoint:
    """One row of the risk-coverage table.

    Attributes:
        threshold: The decision score below which plans ask, in this row.
        executed: Plans decided ``execute`` at this threshold.
        coverage: Their share of all examples.
        accuracy: Share of them that are right (None when none is executed).
    """

    threshold: float
    executed: int
    coverage: float
    accuracy: float | None


@dataclass(frozen=True)
class DecisionSummary:
    """What the decisions of an evaluation run add up to.

    Attributes:
        policy: The scheme, threshold and novelty limit used.
        counts: Examples per action.
        in_domain: Examples whose expected plan is not skip.
        out_of_domain: Examples whose expected plan is skip.
        confident_errors: In-domain examples with a wrong plan decided ``execute``.
        confident_error_rate: ``confident_errors`` over ``in_domain``.
        out_of_domain_executed: Out-of-domain examples decided ``execute`` (some mission would run).
        out_of_domain_executed_rate: Over ``out_of_domain``.
        correct_to_clarification: Right plans decided ``clarify``.
        correct_to_clarification_rate: Over all right plans.
        auroc: AUROC of the decision score as a predictor of a right plan (scored examples).
        reasons: How often each reason code was given.
        risk_coverage: Accuracy of the executed plans against their share, over thresholds.
    """

    policy: dict[str, Any]
    counts: dict[str, int]
    in_domain: int
    out_of_domain: int
    confident_errors: int
    confident_error_rate: float
    out_of_domain_executed: int
    out_of_domain_executed_rate: float | None
    correct_to_clarification: int
    correct_to_clarification_rate: float | None
    auroc: float | None
    reasons: dict[str, int] = field(default_factory=dict)
    risk_coverage: list[CoveragePoint] = field(default_factory=list)


def risk_coverage(
    results: Sequence[ExampleResult],
    policy: DecisionPolicy,
    known_tags: Sequence[str],
    thresholds: Iterable[float] = DEFAULT_THRESHOLDS,
) -> list[CoveragePoint]:
    """For each threshold, how many plans the same policy would execute and how many of those are right."""
    points = []
    for t in sorted({*thresholds, policy.threshold}):
        moved = policy.with_threshold(t)
        executed = [r for r in results if decide_example(r, moved, known_tags).action == "execute"]
        right = sum(r.correct for r in executed)
        coverage = len(executed) / len(results) if results else 0.0
        points.append(CoveragePoint(float(t), len(executed), coverage, right / len(executed) if executed else None))
    return points


def _rate(count: int, total: int) -> float | None:
    return count / total if total else None


def summarise_decisions(
    results: Sequence[ExampleResult], policy: DecisionPolicy, known_tags: Sequence[str]
) -> DecisionSummary:
    """Counts of item 2 of the trust issue over decided results (``with_decision`` first)."""
    ood = [r for r in results if is_out_of_domain(r, policy.skip_tag)]
    ind = [r for r in results if not is_out_of_domain(r, policy.skip_tag)]
    confident_errors = sum(r.decision == "execute" and not r.correct for r in ind)
    ood_executed = sum(r.decision == "execute" for r in ood)
    right = [r for r in results if r.correct]
    to_clarify = sum(r.decision == "clarify" for r in right)
    scored = [r for r in results if r.decision_score is not None]
    return DecisionSummary(
        policy=policy.describe(),
        counts={a: sum(r.decision == a for r in results) for a in ("execute", "clarify", "skip")},
        in_domain=len(ind),
        out_of_domain=len(ood),
        confident_errors=confident_errors,
        confident_error_rate=confident_errors / len(ind) if ind else 0.0,
        out_of_domain_executed=ood_executed,
        out_of_domain_executed_rate=_rate(ood_executed, len(ood)),
        correct_to_clarification=to_clarify,
        correct_to_clarification_rate=_rate(to_clarify, len(right)),
        auroc=auroc([r.decision_score or 0.0 for r in scored], [r.correct for r in scored]) if scored else None,
        reasons=dict(Counter(code for r in results for code in r.decision_reasons).most_common()),
        risk_coverage=risk_coverage(results, policy, known_tags),
    )


def decision_lines(summary: DecisionSummary) -> list[str]:
    """The Markdown section of the report."""
    p = summary.policy
    limit = p.get("novelty_limit")
    how = f"scheme {p['scheme']}, threshold {p['threshold']:g}" + (
        f", novelty limit {limit:.3f}" if limit is not None else ""
    )
    lines = ["## DECISIONS", "", f"Decided as the manager would: {how}.", ""]
    c = summary.counts
    lines += [
        f"execute {c['execute']}, clarify {c['clarify']}, skip {c['skip']}",
        "",
        "| measure | count | share |",
        "|---|---:|---:|",
        f"| confident errors (in-domain wrong plans decided execute) | {summary.confident_errors} "
        f"| {_share(summary.confident_error_rate)} of {summary.in_domain} in-domain |",
        f"| out-of-domain requests decided execute | {summary.out_of_domain_executed} "
        f"| {_share(summary.out_of_domain_executed_rate)} of {summary.out_of_domain} out-of-domain |",
        f"| correct plans sent to clarification | {summary.correct_to_clarification} "
        f"| {_share(summary.correct_to_clarification_rate)} of correct plans |",
        "",
        f"AUROC of the decision score: {'n/a' if summary.auroc is None else f'{summary.auroc:.3f}'}",
    ]
    if summary.reasons:
        lines += ["", "Reasons: " + ", ".join(f"{code} x{n}" for code, n in summary.reasons.items())]
    lines += ["", "| threshold | executed | coverage | accuracy of executed |", "|---:|---:|---:|---:|"]
    for point in summary.risk_coverage:
        mark = " (in use)" if point.threshold == p["threshold"] else ""
        cells = f"{point.executed} | {point.coverage:.1%} | {_share(point.accuracy)}"
        lines.append(f"| {point.threshold:g}{mark} | {cells} |")
    return lines


def _share(value: float | None) -> str:
    return "n/a" if value is None else f"{value:.1%}"


__all__ = [
    "CoveragePoint",
    "DecisionSummary",
    "decide_example",
    "decision_lines",
    "is_out_of_domain",
    "risk_coverage",
    "summarise_decisions",
    "with_decision",
]
