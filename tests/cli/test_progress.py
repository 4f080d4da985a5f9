"""The tqdm bars of `mmf train` and `mmf evaluate` keep a log file short."""

from __future__ import annotations

import pytest

from mmframework.cli.progress import StageProgress, TrainingProgress, duration


def test_a_training_bar_in_a_log_writes_far_fewer_updates_than_steps(capsys: pytest.CaptureFixture[str]) -> None:
    bar = TrainingProgress()
    for step in range(1, 2001):
        bar(step, 2000, 1.0 / step, 2000.0 - step)
    bar.close()
    err = capsys.readouterr().err  # captured: not a terminal
    updates = err.splitlines()
    assert "\r" not in err and len(updates) <= 12, updates  # the first step, each tenth, "done in"
    assert "step 2000/2000" in err and "loss 0.0005" in err and "done in" in err


def test_each_evaluation_stage_gets_its_own_bar(capsys: pytest.CaptureFixture[str]) -> None:
    progress = StageProgress()
    for stage in ("plans", "confidence"):
        for done in range(1, 301):
            progress(stage, done, 300)
    err = capsys.readouterr().err
    assert "plans" in err and "confidence" in err and err.count("300/300") == 2


def test_duration_reads_like_the_epoch_table() -> None:
    assert (duration(6.4), duration(245), duration(3723)) == ("0m06s", "4m05s", "1h02m03s")
