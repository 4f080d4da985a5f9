"""Pure evaluation metrics on hand-made results."""

from __future__ import annotations

import pytest

from mmframework.evaluation.metrics import (
    ExampleResult,
    batch_accuracy,
    confusion,
    context_split,
    count_invented,
    summary_stats,
)
from mmframework.planner.plan import Plan

GATE = "find yellow buoy, pass through"


def result(batch: str, target: str, predicted: str, *, ctx: bool = False, free: str | None = None) -> ExampleResult:
    return ExampleResult(
        batch, "classic", "cmd", ctx, target, predicted, constrained_plan=predicted, unconstrained_plan=free
    )


def test_plan_parse_and_unknown_tags() -> None:
    assert Plan.parse("a, b ,c").tags == ("a", "b", "c")
    assert Plan.parse(" find   buoy,,surface ").text == "find buoy, surface"
    assert Plan.parse("").tags == ()
    assert Plan.parse("survey, fly away").unknown(["survey"]) == ("fly away",)


def test_summary_stats() -> None:
    stats = summary_stats([1.0, 2.0, 3.0, 4.0])
    assert stats is not None
    assert (stats.mean, stats.median, stats.min, stats.max) == (2.5, 2.5, 1.0, 4.0)
    assert stats.std == pytest.approx(1.118, abs=1e-3)
    assert summary_stats([]) is None


def test_batch_accuracy_lists_wrong_answers_most_frequent_first() -> None:
    results = [
        result("gate", GATE, GATE, ctx=True),
        result("gate", GATE, "pass through", ctx=True),
        result("gate", GATE, "pass through", ctx=True),
        result("gate", GATE, "surface", ctx=True),
        result("surface", "surface", "surface"),
    ]
    gate, surface = batch_accuracy(results)
    assert (gate.count, gate.correct, gate.accuracy, gate.context_dependent) == (4, 1, 0.25, True)
    assert list(gate.wrong_answers.items()) == [("pass through", 2), ("surface", 1)]
    assert surface.accuracy == 1.0 and surface.wrong_answers == {}


def test_confusion_table() -> None:
    results = [result("g", GATE, "pass through"), result("g", GATE, GATE), result("s", "surface", "surface")]
    table = confusion(results)
    assert table.expected == [GATE, "surface"]
    assert table.predicted == [GATE, "surface", "pass through"]
    assert table.count(GATE, "pass through") == 1 and table.count("surface", GATE) == 0


def test_context_split() -> None:
    results = [result("g", GATE, GATE, ctx=True), result("g", GATE, "x", ctx=True), result("s", "a", "a")]
    split = context_split(results)
    assert split["context_dependent"].accuracy == 0.5
    assert split["context_free"].accuracy == 1.0
    assert context_split([])["context_free"].accuracy is None


def test_invented_tags_constrained_and_unconstrained() -> None:
    known = ["surface", "pass through"]
    results = [result("s", "surface", "surface", free="surface now"), result("s", "surface", "surface", free="surface")]
    invented = count_invented(results, known)
    assert (invented.constrained, invented.unconstrained) == (0, 1)
    assert invented.examples == {"surface now": 1}
    assert invented.unconstrained_accuracy == 0.5
    assert count_invented([result("s", "surface", "surface")], known).unconstrained is None
