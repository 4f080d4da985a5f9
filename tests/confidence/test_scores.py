"""The formulas of thesis 4.4."""

from __future__ import annotations

import pytest

from mmframework.confidence.scores import (
    confidence_score,
    observed_consistency,
    parse_reflection,
    self_reflection_certainty,
)
from mmframework.planner.plan import Plan


def test_observed_consistency_is_the_share_of_equal_plans() -> None:
    plans = [Plan.parse("pass through")] * 5 + [Plan.parse("find yellow buoy, pass through")] * 2
    assert observed_consistency(Plan.parse("pass through"), plans) == pytest.approx(500 / 7)


def test_observed_consistency_compares_tags_not_spelling() -> None:
    # Whitespace and an empty trailing part spell the same plan; another order is another plan.
    spelt = [Plan.parse(" pass  through "), Plan.parse("pass through,"), Plan.parse("surface,pass through")]
    assert observed_consistency(Plan.parse("pass through"), spelt) == pytest.approx(200 / 3)
    assert observed_consistency(Plan.parse("pass through, surface"), spelt) == 0.0


def test_observed_consistency_without_variants_is_zero() -> None:
    assert observed_consistency(Plan.parse("surface"), []) == 0.0


@pytest.mark.parametrize(
    ("answer", "value"),
    [
        ("1.0", 1.0),
        ("0.5", 0.5),
        ("0.0", 0.0),
        (" 1 ", 1.0),
        ("1.00", 1.0),
        ("0.5.", 0.5),
        ("0", 0.0),
        ("yes", 0.5),
        ("", 0.5),
        ("0.7", 0.5),
        ("2.0", 0.5),
        ("1.0 if correct", 0.5),
    ],
)
def test_parse_reflection(answer: str, value: float) -> None:
    assert parse_reflection(answer) == value


def test_self_reflection_certainty_is_the_mean_in_percent() -> None:
    assert self_reflection_certainty(["1.0", "1.0", "0.5", "0.0", "garbage"]) == pytest.approx(60.0)
    assert self_reflection_certainty([]) == 0.0


def test_confidence_score_weights_oc_by_beta() -> None:
    assert confidence_score(100.0, 0.0, 0.8) == pytest.approx(80.0)
    assert confidence_score(50.0, 100.0, 0.7) == pytest.approx(65.0)


def test_confidence_score_rejects_bad_beta() -> None:
    with pytest.raises(ValueError, match="beta must be in"):
        confidence_score(1.0, 1.0, 1.5)
