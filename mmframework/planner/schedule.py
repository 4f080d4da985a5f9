"""Pure training-control rules: learning-rate schedule, early stopping, best epoch.

Kept free of torch so they can be unit-tested on scripted histories.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence


def linear_warmup_decay(step: int, warmup_steps: int, total_steps: int) -> float:
    """Learning-rate multiplier: linear warm-up to 1, then linear decay to 0.

    Args:
        step: Optimiser steps already taken (0-based).
        warmup_steps: Length of the warm-up.
        total_steps: Step at which the multiplier reaches zero.

    Returns:
        A factor in ``[0, 1]``.
    """
    if step < warmup_steps:
        return (step + 1) / (warmup_steps + 1)
    remaining = total_steps - step
    span = max(1, total_steps - warmup_steps)
    return max(0.0, remaining / span)


def should_stop_early(losses: Sequence[float], patience: int, threshold: float) -> bool:
    """Whether the loss has been flat for ``patience`` consecutive epochs.

    An epoch is flat when the loss moved by less than ``threshold`` of its previous
    value: ``|loss[i] - loss[i-1]| < threshold * loss[i-1]``. The rule follows the
    thesis: a loss that stops moving means the model is no longer learning and
    risks memorising the examples. The change is relative because an absolute 0.05
    stops any run whose loss is already below 0.05, the usual state after two
    epochs; thesis Table 1 (losses 0.11, 0.08, 0.07, 0.06, 0.05, 0.044 in epochs
    4 to 9), which the thesis says never came near its 0.05 threshold, only fits
    the relative reading.

    Args:
        losses: One loss per finished epoch, oldest first.
        patience: Consecutive flat epochs needed; ``<= 0`` disables stopping.
        threshold: Relative change below which an epoch counts as flat.

    Returns:
        True when training should stop after the last epoch.
    """
    if patience <= 0 or len(losses) <= patience:
        return False
    recent = losses[-(patience + 1) :]
    return all(abs(b - a) < threshold * abs(a) for a, b in itertools.pairwise(recent))


def best_epoch_index(sequence_accuracies: Sequence[float], val_losses: Sequence[float]) -> int:
    """Index of the epoch with the highest sequence accuracy.

    Ties go to the lower validation loss, then to the earlier epoch.

    Args:
        sequence_accuracies: One value per epoch.
        val_losses: One value per epoch, same length.

    Returns:
        0-based index of the best epoch.

    Raises:
        ValueError: If the history is empty.
    """
    if not sequence_accuracies:
        raise ValueError("empty history")
    return min(
        range(len(sequence_accuracies)),
        key=lambda i: (-sequence_accuracies[i], val_losses[i], i),
    )


# A LoRA step on this project's 2-core machines took 4 to 5 times a frozen-encoder step (RAMI, Zeno).
FULL_STEP_PRIOR = 5.0


class EtaEstimator:
    """Seconds left in a run whose first steps are cheap (frozen encoder, cached states) and the rest full.

    Each kind of step is timed on its own; until a full step has run, a full step is assumed to cost
    ``full_to_cheap`` cheap ones, so the estimate during the cheap epochs is not a fraction of the truth.

    Args:
        cheap_steps: Cheap steps left in the run.
        full_steps: Full steps left in the run.
        full_to_cheap: Prior ratio of a full step's time to a cheap one's.
    """

    def __init__(self, cheap_steps: int, full_steps: int, full_to_cheap: float = FULL_STEP_PRIOR) -> None:
        self.left = {True: cheap_steps, False: full_steps}
        self.seconds = {True: 0.0, False: 0.0}
        self.done = {True: 0, False: 0}
        self.full_to_cheap = full_to_cheap

    def record(self, seconds: float, *, cheap: bool) -> None:
        """One finished step of the given kind took ``seconds`` (validation time included)."""
        self.seconds[cheap] += seconds
        self.done[cheap] += 1
        self.left[cheap] = max(0, self.left[cheap] - 1)

    def remaining(self) -> float:
        """Estimated seconds to the end of the run (0 before any step)."""
        rates = {kind: self.seconds[kind] / self.done[kind] for kind in (True, False) if self.done[kind]}
        if not rates:
            return 0.0
        cheap = rates.get(True, rates.get(False, 0.0) / self.full_to_cheap)
        full = rates.get(False, cheap * self.full_to_cheap)
        return self.left[True] * cheap + self.left[False] * full
