"""AUROC, calibration error, threshold sweep and suggested threshold on hand-made inputs."""

from __future__ import annotations

import pytest

from mmframework.confidence.calibration import (
    ScoredExample,
    auroc,
    average_ranks,
    calibration_report,
    expected_calibration_error,
    reliability_bins,
    suggest_threshold,
    sweep_point,
    threshold_sweep,
)


def test_average_ranks_share_ties() -> None:
    assert average_ranks([10, 20, 20, 30]).tolist() == [1.0, 2.5, 2.5, 4.0]


def test_auroc_perfect_inverted_and_random() -> None:
    assert auroc([90, 80, 20, 10], [True, True, False, False]) == 1.0
    assert auroc([10, 20, 80, 90], [True, True, False, False]) == 0.0
    assert auroc([50, 50, 50, 50], [True, False, True, False]) == 0.5


def test_auroc_counts_ties_as_half() -> None:
    # pairs (pos, neg): (80,60) win, (80,80) tie, (60,60) tie, (60,80) loss -> (1 + 0.5 + 0.5) / 4
    assert auroc([80, 60, 60, 80], [True, True, False, False]) == pytest.approx(0.5)
    # pos {90, 70}, neg {70, 10}: wins 90>70, 90>10, 70>10, tie 70=70 -> 3.5 / 4
    assert auroc([90, 70, 70, 10], [True, True, False, False]) == pytest.approx(0.875)


def test_auroc_undefined_for_one_class() -> None:
    assert auroc([1, 2], [True, True]) is None


def test_auroc_rejects_mismatched_inputs() -> None:
    with pytest.raises(ValueError, match="same length"):
        auroc([1, 2, 3], [True, False])


def test_expected_calibration_error() -> None:
    # bin [0.9, 1.0]: conf 1.0, accuracy 0.5 -> gap 0.5 on half; bin [0.0, 0.1): conf 0, accuracy 0 -> 0
    assert expected_calibration_error([100, 100, 0, 0], [True, False, False, False]) == pytest.approx(0.25)
    assert expected_calibration_error([100, 100], [True, True]) == 0.0
    assert expected_calibration_error([], []) == 0.0


def test_reliability_bins_put_100_in_the_last_bin() -> None:
    bins = reliability_bins([100, 95, 5], [True, True, False], bins=10)
    assert [(b.low, b.count) for b in bins] == [(0.0, 1), (0.9, 2)]


def test_sweep_point() -> None:
    point = sweep_point([90, 80, 60, 30], [True, False, True, False], 50)
    assert point.accepted == 3
    assert point.clarification_rate == pytest.approx(0.25)
    assert point.accepted_error_rate == pytest.approx(1 / 3)
    assert sweep_point([10], [True], 50).accepted_error_rate == 0.0


def test_threshold_sweep_is_in_order() -> None:
    sweep = threshold_sweep([90, 10], [True, False], [0, 50, 100])
    assert [(p.threshold, p.accepted) for p in sweep] == [(0, 2), (50, 1), (100, 0)]


def test_suggested_threshold_is_the_lowest_meeting_the_target() -> None:
    scores = [100, 90, 85, 70, 60, 40]
    labels = [True, True, False, True, False, False]
    # t=40: 3/6 wrong; t=60: 2/5; t=70: 1/4; t=85: 1/3; t=90: 0/2 -> first with error <= 0.25 is 70
    suggested = suggest_threshold(scores, labels, 0.25)
    assert suggested.threshold == 70.0
    assert suggested.accepted_error_rate == pytest.approx(0.25)
    assert suggested.clarification_rate == pytest.approx(2 / 6)
    assert suggest_threshold(scores, labels, 0.0).threshold == 90.0


def test_suggested_threshold_when_only_asking_always_works() -> None:
    suggested = suggest_threshold([100, 50], [False, False], 0.05)
    assert suggested.asks_always and suggested.threshold == 101.0 and suggested.clarification_rate == 1.0


def test_suggested_threshold_rejects_bad_target() -> None:
    with pytest.raises(ValueError, match="target error"):
        suggest_threshold([1], [True], 2.0)


def test_calibration_report_groups_and_gap() -> None:
    examples = [
        ScoredExample("a", True, 100, 100, 100),
        ScoredExample("a", False, 50, 100, 60),
        ScoredExample("b", True, 100, 50, 90),
        ScoredExample("b", True, 80, 0, 64),
    ]
    report = calibration_report(examples, threshold=50, target_error=0.0)
    assert report.overall.share_correct == 0.75
    assert report.overall.mean_correct["oc"] == pytest.approx(280 / 3)
    assert report.overall.mean_incorrect["cs"] == 60
    assert report.cs_gap == pytest.approx((100 + 90 + 64) / 3 - 60)
    assert [b.name for b in report.batches] == ["a", "b"]
    assert report.batches[1].mean_incorrect == {"cs": None, "oc": None, "src": None}
    assert report.auroc["cs"] == 1.0
    assert report.auroc["src"] == pytest.approx((0.5 + 0 + 0) / 3)
    assert report.suggested is not None and report.suggested.threshold == 64
    assert report.as_dict()["overall"]["count"] == 4


def test_calibration_report_without_examples() -> None:
    report = calibration_report([])
    assert report.suggested is None and report.sweep == [] and report.auroc["cs"] is None
