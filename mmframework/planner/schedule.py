"""Pure training-control rules: learning-rate schedule, early stopping, best epoch.

Kept free of torch so they can be unit-tested on scripted histories.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable, Sequence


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
WARMUP_STEPS = 2
"""Steps at the start of each kind that do not count towards its rate: the first full step pays for the switch."""
PRIOR_STEPS = 20
"""How many steps' worth the prior weighs against a kind's first measured steps."""


class EtaEstimator:
    """Seconds left in a training run whose first epochs are cheap (frozen encoder, cached states) and the rest full.

    The run is priced whole: every step and every epoch end (validation, checkpoint) still to come, of both
    kinds. Each kind's step rate is measured on its own steps, after the first ``WARMUP_STEPS`` of it; until
    then a full step costs ``full_to_cheap`` cheap ones (and a cheap one a fifth of a full one, on a resumed
    run), and the measured rate takes over from that prior step by step (``step_rate``). Epoch ends are
    timed apart from the steps, so a validation never counts as a slow step; until one of a kind has been
    timed, it is priced as ``validation_share`` of that kind's epoch of steps (validation examples per
    training example: a forward pass and decoding per example instead of a forward and a backward pass).
    Times come from ``clock``, read at each ``step_done`` and ``epoch_done`` (``record`` and
    ``record_epoch_end`` take measured seconds instead).

    Args:
        cheap_steps: Cheap steps left in the run.
        full_steps: Full steps left in the run.
        full_to_cheap: Prior ratio of a full step's time to a cheap one's.
        steps_per_epoch: Steps in one epoch (0: the run has no epoch ends to price).
        validation_share: Validation examples per training example.
        clock: Seconds of a monotonic clock.
    """

    def __init__(
        self,
        cheap_steps: int,
        full_steps: int,
        full_to_cheap: float = FULL_STEP_PRIOR,
        *,
        steps_per_epoch: int = 0,
        validation_share: float = 0.0,
        clock: Callable[[], float] = time.perf_counter,
    ) -> None:
        self.left = {True: cheap_steps, False: full_steps}
        self.seconds = {True: 0.0, False: 0.0}
        self.done = {True: 0, False: 0}
        self.seen = {True: 0, False: 0}
        self._prior_first = {True: False, False: False}  # whether the other kind's rate priced this one first
        self.end_seconds = {True: 0.0, False: 0.0}
        self.ends_done = {True: 0, False: 0}
        per_epoch = max(1, steps_per_epoch)
        self.epochs = {kind: -(-steps // per_epoch) if steps_per_epoch else 0 for kind, steps in self.left.items()}
        self.full_to_cheap = full_to_cheap
        self.steps_per_epoch = steps_per_epoch
        self.validation_share = validation_share
        self.clock = clock
        self._mark = clock()

    def step_done(self, *, cheap: bool) -> None:
        """An optimiser step of the given kind ended now."""
        now = self.clock()
        self.record(now - self._mark, cheap=cheap)
        self._mark = now

    def epoch_done(self, *, cheap: bool) -> None:
        """An epoch's end (validation, checkpoint) after its last step ended now."""
        now = self.clock()
        self.record_epoch_end(now - self._mark, cheap=cheap)
        self._mark = now

    def record(self, seconds: float, *, cheap: bool) -> None:
        """One finished step of the given kind took ``seconds``."""
        if not self.seen[cheap]:
            self._prior_first[cheap] = self.done[not cheap] > 0
        self.seen[cheap] += 1
        self.left[cheap] = max(0, self.left[cheap] - 1)
        if self.seen[cheap] > WARMUP_STEPS or self.left[cheap] == 0:
            self.seconds[cheap] += seconds
            self.done[cheap] += 1

    def record_epoch_end(self, seconds: float, *, cheap: bool) -> None:
        """One epoch end of the given kind took ``seconds``."""
        self.end_seconds[cheap] += seconds
        self.ends_done[cheap] += 1

    def step_rate(self, *, cheap: bool) -> float | None:
        """Seconds per step of a kind (None before any step has been timed).

        A kind measured alone is its mean step. A kind whose rate the prior gave first moves from the prior to
        its own mean as its steps come in (the prior counts as ``PRIOR_STEPS`` steps), so the estimate does not
        jump when the phase changes.
        """
        other = not cheap
        if not self.done[other]:
            return self.seconds[cheap] / self.done[cheap] if self.done[cheap] else None
        other_rate = self.seconds[other] / self.done[other]
        prior = other_rate * (self.full_to_cheap if other else 1 / self.full_to_cheap)
        if not self.done[cheap] or not self._prior_first[cheap]:
            return self.seconds[cheap] / self.done[cheap] if self.done[cheap] else prior
        return (prior * PRIOR_STEPS + self.seconds[cheap]) / (PRIOR_STEPS + self.done[cheap])

    def _epoch_end(self, cheap: bool, step: float) -> float:
        if self.ends_done[cheap]:
            return self.end_seconds[cheap] / self.ends_done[cheap]
        return self.validation_share * self.steps_per_epoch * step

    def remaining(self) -> float:
        """Estimated seconds to the end of the run (0 before any step has been timed)."""
        total = 0.0
        for kind in (True, False):
            step = self.step_rate(cheap=kind)
            if step is None:
                return 0.0
            ends = self.epochs[kind] - self.ends_done[kind]  # the one under way included
            total += self.left[kind] * step + max(0, ends) * self._epoch_end(kind, step)
        return total
