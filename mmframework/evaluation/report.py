"""The evaluation report: built from example results, written as JSON and Markdown.

The Markdown follows the thesis's "DETAILED METRICS REPORT" (7.1): loss, token accuracy and
sequence accuracy statistics, then what the thesis shows in figures: accuracy per batch with the
wrong answers, the context-dependent / context-free split, invented tags, the confusion table and
the confidence calibration.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

from mmframework.confidence.calibration import CalibrationReport, ScoredExample, calibration_report
from mmframework.evaluation.decisions import DecisionSummary, decision_lines, summarise_decisions, with_decision
from mmframework.evaluation.metrics import (
    BatchAccuracy,
    Confusion,
    ExampleResult,
    InventedTags,
    SplitAccuracy,
    Stats,
    batch_accuracy,
    confusion,
    context_split,
    count_invented,
    prompt_type_split,
    summary_stats,
)
from mmframework.planner.plan import Plan

if TYPE_CHECKING:
    from mmframework.confidence.decision import DecisionPolicy


@dataclass(frozen=True)
class EvaluationReport:
    """Everything ``mmf evaluate`` reports.

    Attributes:
        vehicle: Vehicle name.
        source: Where the examples came from.
        count: Examples evaluated.
        loss: Loss statistics; None when the backend cannot score targets.
        token_accuracy: Token accuracy statistics.
        sequence_accuracy: Sequence accuracy statistics.
        perfect_matches: Examples generated exactly.
        batches: Accuracy per batch.
        confusion: Expected vs predicted plans.
        context: Context-dependent vs context-free accuracy.
        prompt_types: Accuracy per prompt type.
        invented: Invented tags with the constraint on and off.
        calibration: Confidence report; None when confidence was off.
        settings: How the run was made (decoding, paraphraser, seed, ...).
        results: Every example, with its decision when a policy was given.
        decisions: The decision counts and the risk-coverage table; None without a policy.
    """

    vehicle: str
    source: str
    count: int
    loss: Stats | None
    token_accuracy: Stats | None
    sequence_accuracy: Stats | None
    perfect_matches: int
    batches: list[BatchAccuracy]
    confusion: Confusion
    context: dict[str, SplitAccuracy]
    prompt_types: dict[str, SplitAccuracy]
    invented: InventedTags
    calibration: CalibrationReport | None
    settings: dict[str, Any] = field(default_factory=dict)
    results: list[ExampleResult] = field(default_factory=list)
    decisions: DecisionSummary | None = None

    @property
    def accuracy(self) -> float:
        """Overall sequence accuracy."""
        return self.perfect_matches / self.count if self.count else 0.0


def build_report(
    vehicle: str,
    source: str,
    results: Sequence[ExampleResult],
    known_tags: Sequence[str],
    *,
    threshold: float = 50.0,
    target_error: float = 0.05,
    settings: dict[str, Any] | None = None,
    policy: DecisionPolicy | None = None,
) -> EvaluationReport:
    """Compute every metric of the report from the example results; with ``policy``, decide every plan."""
    decisions = None
    if policy is not None:
        results = [with_decision(r, policy, known_tags) for r in results]
        decisions = summarise_decisions(results, policy, known_tags)
    losses = [r.loss for r in results if r.loss is not None]
    scored = [r for r in results if r.cs is not None and r.oc is not None and r.src is not None]
    calibration = None
    if scored:
        calibration = calibration_report(
            [ScoredExample(r.batch_id, r.correct, r.oc or 0.0, r.src or 0.0, r.cs or 0.0) for r in scored],
            threshold=threshold,
            target_error=target_error,
        )
    return EvaluationReport(
        vehicle=vehicle,
        source=source,
        count=len(results),
        loss=summary_stats(losses) if len(losses) == len(results) else None,
        token_accuracy=summary_stats([r.token_accuracy for r in results]),
        sequence_accuracy=summary_stats([float(r.correct) for r in results]),
        perfect_matches=sum(r.correct for r in results),
        batches=batch_accuracy(results),
        confusion=confusion(results),
        context=context_split(results),
        prompt_types=prompt_type_split(results),
        invented=count_invented(results, known_tags),
        calibration=calibration,
        settings=dict(settings or {}),
        results=list(results),
        decisions=decisions,
    )


def report_to_dict(report: EvaluationReport) -> dict[str, Any]:
    """A JSON-ready dictionary of the report (the confusion table as a list of cells)."""
    data = asdict(report)
    data["accuracy"] = report.accuracy
    data["confusion"] = {
        "expected": report.confusion.expected,
        "predicted": report.confusion.predicted,
        "cells": [{"expected": e, "predicted": p, "count": n} for (e, p), n in report.confusion.counts.items()],
    }
    data["context"] = {k: {**asdict(v), "accuracy": v.accuracy} for k, v in report.context.items()}
    data["prompt_types"] = {k: {**asdict(v), "accuracy": v.accuracy} for k, v in report.prompt_types.items()}
    data["batches"] = [{**asdict(b), "accuracy": b.accuracy} for b in report.batches]
    data["results"] = [{**asdict(r), "correct": r.correct, "token_accuracy": r.token_accuracy} for r in report.results]
    return data


def _f(value: float | None, digits: int = 4) -> str:
    return "n/a" if value is None else f"{value:.{digits}f}"


def _pct(value: float | None) -> str:
    return "n/a" if value is None else f"{value:.1f}"


def _stats_block(title: str, what: str, stats: Stats | None, count: int, digits: int) -> list[str]:
    lines = [f"## {title}", "", "---", "", f"Total examples evaluated: {count}", ""]
    if stats is None:
        return [*lines, f"{what.capitalize()}: n/a (the backend cannot score targets)", "", "---", ""]
    rows = (
        (f"Mean {what}", stats.mean),
        (f"Median {what}", stats.median),
        ("Std dev", stats.std),
        (f"Min {what}", stats.min),
        (f"Max {what}", stats.max),
    )
    for label, value in rows:
        lines += [f"{label}: {value:.{digits}f}", ""]
    return [*lines, "---", ""]


def render_markdown(report: EvaluationReport) -> str:
    """The report as Markdown, in the thesis's "DETAILED METRICS REPORT" form."""
    n = report.count
    lines = [f"# DETAILED METRICS REPORT: {report.vehicle}", "", f"Examples: {report.source}", ""]
    if report.settings:
        lines += ["Settings: " + ", ".join(f"{k} {v}" for k, v in report.settings.items()), ""]
    lines += _stats_block("LOSS METRICS", "loss", report.loss, n, 6)
    lines += _stats_block("TOKEN ACCURACY METRICS", "token accuracy", report.token_accuracy, n, 4)
    seq = report.sequence_accuracy
    lines += [
        "## SEQUENCE ACCURACY METRICS",
        "",
        "---",
        "",
        f"Total examples evaluated: {n}",
        "",
        f"Mean sequence accuracy: {_f(seq.mean if seq else None)}",
        "",
        f"Median sequence accuracy: {_f(seq.median if seq else None)}",
        "",
        f"Perfect matches (seq_acc = 1.0): {report.perfect_matches}/{n}",
        "",
        "---",
        "",
    ]
    lines += [
        "## CONTEXT-DEPENDENT VS CONTEXT-FREE REQUESTS",
        "",
        "| requests | examples | correct | accuracy |",
        "|---|---:|---:|---:|",
    ]
    for key, label in (("context_dependent", "context-dependent"), ("context_free", "context-free")):
        split = report.context[key]
        lines.append(f"| {label} | {split.count} | {split.correct} | {_f(split.accuracy)} |")
    lines += ["", "| prompt type | examples | correct | accuracy |", "|---|---:|---:|---:|"]
    for kind, split in report.prompt_types.items():
        lines.append(f"| {kind} | {split.count} | {split.correct} | {_f(split.accuracy)} |")
    inv = report.invented
    unconstrained = "not run" if inv.unconstrained is None else str(inv.unconstrained)
    constrained = "not run" if inv.constrained is None else str(inv.constrained)
    lines += [
        "",
        "## INVENTED TAGS",
        "",
        f"invented tags: constrained {constrained}, unconstrained {unconstrained}",
    ]
    if inv.unconstrained_accuracy is not None:
        lines.append(f"(sequence accuracy with the constraint off: {inv.unconstrained_accuracy:.4f})")
    if inv.examples:
        lines.append("invented: " + ", ".join(f"'{t}' x{c}" for t, c in list(inv.examples.items())[:10]))
    lines += [
        "",
        "## ACCURACY PER BATCH",
        "",
        "| # | batch | expected plan | examples | accuracy | wrong answers |",
        "|---:|---|---|---:|---:|---|",
    ]
    for i, b in enumerate(report.batches, start=1):
        wrong = "; ".join(f"{Plan.parse(p).label()} x{c}" for p, c in b.wrong_answers.items()) or "-"
        ctx = " (context)" if b.context_dependent else ""
        lines.append(
            f"| {i} | {b.batch_id}{ctx} | {Plan.parse(b.target).label()} | {b.count} | {b.accuracy:.2f} | {wrong} |"
        )
    lines += ["", *_confusion_lines(report.confusion)]
    if report.calibration is not None:
        lines += ["", *_calibration_lines(report.calibration)]
    if report.decisions is not None:
        lines += ["", *decision_lines(report.decisions)]
    return "\n".join(lines).rstrip() + "\n"


def _confusion_lines(table: Confusion) -> list[str]:
    codes = {p: f"P{i}" for i, p in enumerate(table.predicted, start=1)}
    lines = [
        "## CONFUSION (expected rows, predicted columns)",
        "",
        "| expected \\ predicted | " + " | ".join(codes[p] for p in table.predicted) + " |",
        "|---|" + "---:|" * len(table.predicted),
    ]
    for e in table.expected:
        cells = [str(table.count(e, p)) if table.count(e, p) else "." for p in table.predicted]
        code = f"{codes[e]} " if e in codes else ""
        lines.append(f"| {code}{e} | " + " | ".join(cells) + " |")
    lines += ["", "Columns: " + "; ".join(f"{c} = {p}" for p, c in codes.items())]
    return lines


def _calibration_lines(cal: CalibrationReport) -> list[str]:
    lines = [
        "## CONFIDENCE CALIBRATION",
        "",
        "| group | examples | share correct | OC (correct / incorrect) | SRC (correct / incorrect) "
        "| CS (correct / incorrect) |",
        "|---|---:|---:|---|---|---|",
    ]
    for g in [cal.overall, *cal.batches]:
        cols = [f"{_pct(g.mean_correct[s])} / {_pct(g.mean_incorrect[s])}" for s in ("oc", "src", "cs")]
        lines.append(f"| {g.name} | {g.count} | {g.share_correct:.2f} | " + " | ".join(cols) + " |")
    lines += ["", "| score | AUROC (predicting a correct plan) | expected calibration error |", "|---|---:|---:|"]
    for s in ("cs", "oc", "src"):
        lines.append(f"| {s.upper()} | {_f(cal.auroc[s], 3)} | {cal.ece[s]:.3f} |")
    lines.append("")
    if cal.cs_gap is not None:
        lines.append(f"CS gap (mean CS of correct minus incorrect plans): {cal.cs_gap:.1f} points")
    if cal.at_threshold is not None:
        p = cal.at_threshold
        lines.append(
            f"At the spec's threshold {cal.threshold:g}: {p.clarification_rate:.1%} sent to clarification, "
            f"{p.accepted_error_rate:.1%} of accepted plans wrong"
        )
    if cal.suggested is not None:
        sug = cal.suggested
        if sug.asks_always:
            lines.append(
                f"Suggested threshold for target error {sug.target_error:.1%}: none short of clarifying "
                f"every plan ({sug.threshold:g})"
            )
        else:
            lines.append(
                f"Suggested threshold for target error {sug.target_error:.1%}: {sug.threshold:.1f} "
                f"({sug.clarification_rate:.1%} sent to clarification, {sug.accepted_error_rate:.1%} "
                f"of accepted plans wrong)"
            )
    lines += ["", "| threshold | sent to clarification | accepted | accepted plans wrong |", "|---:|---:|---:|---:|"]
    for p in cal.sweep:
        lines.append(f"| {p.threshold:g} | {p.clarification_rate:.1%} | {p.accepted} | {p.accepted_error_rate:.1%} |")
    return lines


__all__ = ["EvaluationReport", "build_report", "render_markdown", "report_to_dict"]
