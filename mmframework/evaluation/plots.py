"""PNG figures: training curves (thesis figure 10), confidence summaries (figures 11-33), calibration.

matplotlib is imported inside each function with the non-interactive Agg backend, so importing
this module costs nothing and no display is needed. Every figure is written atomically.
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mmframework.fileio import write_bytes_atomic

if TYPE_CHECKING:
    from mmframework.confidence.calibration import CalibrationReport, GroupSummary
    from mmframework.evaluation.report import EvaluationReport
    from mmframework.planner.backend import EpochMetrics
    from mmframework.training import TrainOutcome

CURVES_FILE = "training_curves.png"
"""The training curves' file in a model folder."""

COLOURS = {"correct": "#4c72b0", "oc": "#55a868", "src": "#c44e52", "cs": "#8172b2"}


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def _save(fig: Any, path: Path) -> Path:
    plt = _pyplot()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    write_bytes_atomic(path, buffer.getvalue())
    return path


def plot_training_curves(
    history: Sequence[EpochMetrics], path: Path, *, title: str = "training", validated: bool = True
) -> Path:
    """Losses and validation accuracies per epoch, like thesis figure 10.

    A run without validation examples (a refit) has only its training loss to draw.
    """
    plt = _pyplot()
    epochs = [h.epoch for h in history]
    fig, axes = plt.subplots(1, 2 if validated else 1, figsize=(10 if validated else 5, 3.8), squeeze=False)
    left = axes[0][0]
    left.plot(epochs, [h.train_loss for h in history], marker="o", label="training loss")
    losses = [h.train_loss for h in history]
    if validated:
        left.plot(epochs, [h.val_loss for h in history], marker="o", label="validation loss")
        losses += [h.val_loss for h in history]
    left.set_xlabel("epoch")
    left.set_ylabel("loss")
    left.set_yscale("log" if all(loss > 0 for loss in losses) else "linear")
    left.legend()
    if validated:
        right = axes[0][1]
        right.plot(epochs, [h.token_accuracy for h in history], marker="o", label="token accuracy")
        right.plot(epochs, [h.sequence_accuracy for h in history], marker="o", label="sequence accuracy")
        right.set_xlabel("epoch")
        right.set_ylim(0, 1.02)
        right.legend()
    fig.suptitle(title)
    return _save(fig, path)


def draw_training_curves(outcome: TrainOutcome) -> Path | None:
    """The curves of a run ``train_vehicle`` just trained, written into its model folder (``CURVES_FILE``).

    Pass it as ``train_vehicle(..., on_trained=draw_training_curves)``; None when the run has no history.
    """
    if outcome.result is None or not outcome.result.history:
        return None
    refit = bool(outcome.metadata.get("refit"))
    title = f"{outcome.metadata.get('vehicle', 'model')} training" + (" (refit: no validation)" if refit else "")
    path = outcome.adapter_dir / CURVES_FILE
    return plot_training_curves(outcome.result.history, path, title=title, validated=not refit)


def _group_axes(axes: Sequence[Any], group: GroupSummary, title: str) -> None:
    names = ("oc", "src", "cs")
    first, correct, wrong = axes
    values = [100 * group.share_correct, *(group.mean_all[s] or 0.0 for s in names)]
    first.bar(["correct %", "OC", "SRC", "CS"], values, color=[COLOURS[k] for k in ("correct", *names)])
    first.set_ylim(0, 105)
    first.set_title(title, fontsize=9)
    for ax, means, label in ((correct, group.mean_correct, "correct"), (wrong, group.mean_incorrect, "incorrect")):
        ax.bar(["OC", "SRC", "CS"], [means[s] or 0.0 for s in names], color=[COLOURS[s] for s in names])
        ax.set_ylim(0, 105)
        ax.set_title(f"mean scores, {label} plans", fontsize=9)


def plot_confidence_summary(calibration: CalibrationReport, path: Path, *, title: str) -> Path:
    """Share correct vs mean OC/SRC/CS, then the means for correct and incorrect plans (thesis figure 11)."""
    plt = _pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.4))
    _group_axes(axes, calibration.overall, title)
    return _save(fig, path)


def plot_batches(report: EvaluationReport, path: Path) -> Path:
    """One row per batch: accuracy and scores (figures 12-32), with the batch's wrong answers listed."""
    plt = _pyplot()
    cal = report.calibration
    groups = {g.name: g for g in cal.batches} if cal is not None else {}
    rows = max(1, len(report.batches))
    fig, axes = plt.subplots(rows, 4, figsize=(15, 2.6 * rows), squeeze=False)
    for row, batch in zip(axes, report.batches, strict=False):
        group = groups.get(batch.batch_id)
        title = f"{batch.batch_id}: {batch.target} ({batch.count})"
        if group is not None:
            _group_axes(row[:3], group, title)
        else:
            row[0].bar(["correct %"], [100 * batch.accuracy], color=COLOURS["correct"])
            row[0].set_ylim(0, 105)
            row[0].set_title(title, fontsize=9)
            row[1].axis("off")
            row[2].axis("off")
        wrong = list(batch.wrong_answers.items())[:6]
        ax = row[3]
        if wrong:
            ax.barh([p or "(empty)" for p, _ in wrong][::-1], [c for _, c in wrong][::-1], color="#dd8452")
            ax.tick_params(axis="y", labelsize=7)
            ax.set_title("wrong answers", fontsize=9)
        else:
            ax.axis("off")
            ax.text(0.5, 0.5, "no wrong answers", ha="center", va="center")
    fig.tight_layout()
    return _save(fig, path)


def plot_calibration(calibration: CalibrationReport, path: Path) -> Path:
    """Reliability diagram of CS, and the threshold sweep (clarification vs accepted-plan error)."""
    plt = _pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.8))
    bins = calibration.reliability
    left.plot([0, 1], [0, 1], linestyle="--", color="grey", label="perfect calibration")
    left.bar(
        [(b.low + b.high) / 2 for b in bins],
        [b.accuracy for b in bins],
        width=[(b.high - b.low) * 0.9 for b in bins],
        alpha=0.7,
        label="share correct",
    )
    left.set_xlabel("CS / 100")
    left.set_ylabel("share correct")
    left.set_title(f"reliability (ECE {calibration.ece['cs']:.3f})", fontsize=9)
    left.legend(fontsize=8)
    sweep = calibration.sweep
    right.plot(
        [p.threshold for p in sweep], [p.clarification_rate for p in sweep], marker=".", label="sent to clarification"
    )
    right.plot(
        [p.threshold for p in sweep], [p.accepted_error_rate for p in sweep], marker=".", label="accepted plans wrong"
    )
    right.axvline(calibration.threshold, color="grey", linestyle=":", label="spec threshold")
    if calibration.suggested is not None and not calibration.suggested.asks_always:
        right.axvline(calibration.suggested.threshold, color="#c44e52", linestyle="--", label="suggested")
    right.set_xlabel("CS threshold")
    right.set_ylim(0, 1.02)
    right.legend(fontsize=8)
    right.set_title("threshold sweep", fontsize=9)
    return _save(fig, path)


__all__ = [
    "CURVES_FILE",
    "draw_training_curves",
    "plot_batches",
    "plot_calibration",
    "plot_confidence_summary",
    "plot_training_curves",
]
