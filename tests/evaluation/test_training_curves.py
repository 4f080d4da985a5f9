"""The training-curves figure: a refit, which has no validation figures, draws its training loss alone."""

from __future__ import annotations

from pathlib import Path

import matplotlib.image

from mmframework.evaluation.plots import plot_training_curves
from mmframework.planner.backend import EpochMetrics


def _history(validated: bool) -> list[EpochMetrics]:
    scale = 1.0 if validated else 0.0  # a refit's history holds zeros where validation would be
    return [
        EpochMetrics(
            epoch=e,
            train_loss=1.0 / e,
            val_loss=scale * 0.8 / e,
            token_accuracy=scale * 0.5,
            sequence_accuracy=scale * 0.4,
            seconds=1.0,
            steps=4 * e,
        )
        for e in (1, 2, 3)
    ]


def test_a_refit_draws_one_panel_and_a_usual_run_two(tmp_path: Path) -> None:
    usual = plot_training_curves(_history(True), tmp_path / "usual.png")
    refit = plot_training_curves(_history(False), tmp_path / "refit.png", validated=False)
    usual_width = matplotlib.image.imread(usual).shape[1]
    refit_width = matplotlib.image.imread(refit).shape[1]
    assert refit_width < 0.7 * usual_width
