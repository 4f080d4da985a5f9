"""The training ETA on a fake clock: two-phase schedules shaped like the bundled vehicles' runs.

The training loop's calls are replayed as ``run_training`` makes them (``step_done`` after each optimiser step,
``epoch_done`` after validation and the checkpoint), each after the fake clock moved by what that step took: a
phase's steps vary, the first full step pays for the switch, every 97th step stalls (the machine is shared),
and epoch ends take their own time. The shapes come from the committed models' epoch times on this
project's 2-core machines (their ``metadata.json`` histories): RAMI 5 cheap epochs of 253 steps at ~0.09 s and
2 full ones at ~0.45 s, with validation; Zeno 2 cheap epochs of 159 steps at ~0.06 s and 11 full ones at ~0.45
s, a refit without validation, so a full step costs 7x a cheap one against the 5x prior.
"""

from __future__ import annotations

import io
import random
import re
from dataclasses import dataclass

import pytest

from mmframework.cli.progress import TrainingProgress, duration
from mmframework.planner.schedule import EtaEstimator


@dataclass(frozen=True)
class Shape:
    cheap_epochs: int
    full_epochs: int
    steps_per_epoch: int
    cheap_step: float
    full_step: float
    cheap_end: float
    full_end: float
    validation_share: float


COUNTDOWN_S = 10.0
RAMI = Shape(5, 2, 253, 0.087, 0.45, 6.0, 15.0, 687 / 2748)
ZENO = Shape(2, 11, 159, 0.064, 0.46, 0.3, 0.5, 0.0)


class FakeClock:
    def __init__(self) -> None:
        self.now = 1000.0

    def __call__(self) -> float:
        return self.now


def replay(shape: Shape, seed: int = 7) -> tuple[list[float], list[float], TrainingProgress, io.StringIO]:
    """The ETA after every step, and the fake time then, through the bar as `mmf train` shows it."""
    rng = random.Random(seed)
    clock = FakeClock()
    cheap, full = shape.cheap_epochs * shape.steps_per_epoch, shape.full_epochs * shape.steps_per_epoch
    eta = EtaEstimator(
        cheap, full, steps_per_epoch=shape.steps_per_epoch, validation_share=shape.validation_share, clock=clock
    )
    log = io.StringIO()  # not a terminal: whole lines every interval
    bar = TrainingProgress(stream=log, clock=clock, interval=60.0)
    etas: list[float] = []
    times: list[float] = []
    step = 0
    for epoch in range(1, shape.cheap_epochs + shape.full_epochs + 1):
        is_cheap = epoch <= shape.cheap_epochs
        for k in range(shape.steps_per_epoch):
            seconds = (shape.cheap_step if is_cheap else shape.full_step) * rng.uniform(0.75, 1.25)
            if not is_cheap and epoch == shape.cheap_epochs + 1 and k == 0:
                seconds *= 10  # the first step with the encoder in the graph
            if (step + 1) % 97 == 0:
                seconds *= 3
            clock.now += seconds
            step += 1
            eta.step_done(cheap=is_cheap)
            bar(step, cheap + full, 1.0 / step, eta.remaining())
            etas.append(eta.remaining())
            times.append(clock.now)
        clock.now += (shape.cheap_end if is_cheap else shape.full_end) * rng.uniform(0.9, 1.1)
        eta.epoch_done(cheap=is_cheap)
    times.append(clock.now)  # the end of the run: after the last epoch's end
    bar.close()
    return etas, times, bar, log


@pytest.mark.parametrize("shape", [RAMI, ZENO], ids=["rami", "zeno"])
def test_the_eta_never_jumps_more_than_twofold_between_updates_once_5_percent_is_done(shape: Shape) -> None:
    etas, _, _, _ = replay(shape)
    start = len(etas) // 20
    # The last seconds are a countdown: 0.97 s to 0.50 s is one step, not a jump.
    pairs = [(a, b) for a, b in zip(etas[start:], etas[start + 1 :], strict=False) if min(a, b) >= COUNTDOWN_S]
    assert len(pairs) > 0.9 * (len(etas) - start)
    assert max(max(a, b) / min(a, b) for a, b in pairs) <= 2.0


def test_the_eta_at_10_percent_of_a_rami_shaped_run_is_within_30_percent_of_the_time_left() -> None:
    etas, times, _, _ = replay(RAMI)
    at = len(etas) // 10 - 1
    left = times[-1] - times[at]
    assert etas[at] == pytest.approx(left, rel=0.30)


def test_a_log_gets_a_whole_line_every_interval_not_one_per_step() -> None:
    _, times, _, log = replay(RAMI)
    lines = log.getvalue().splitlines(keepends=True)
    minutes = (times[-1] - times[0]) / 60
    assert len(lines) <= minutes + 10 + 3 and "\r" not in log.getvalue()  # a minute apart, and each tenth
    tenths = [line for line in lines if re.search(r"\((10|20|30|40|50|60|70|80|90|100)%\)", line)]
    assert len(tenths) >= 10
    assert all(line.endswith("\n") for line in lines)
    assert lines[0].startswith("  step 1/1771 (0%), loss 1.0000, elapsed ")
    assert lines[-2].startswith("  step 1771/1771 (100%), loss 0.0006")
    assert lines[-1] == f"  done in {duration(times[-1] - FakeClock().now)}\n"
