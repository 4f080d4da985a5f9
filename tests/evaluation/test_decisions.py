"""Decisions in the evaluation report: every case decided as the manager would, the counts, risk-coverage."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mmframework.confidence.decision import DecisionPolicy
from mmframework.evaluation import write_report
from mmframework.evaluation.decisions import risk_coverage, summarise_decisions, with_decision
from mmframework.evaluation.metrics import ExampleResult
from mmframework.evaluation.report import build_report, render_markdown

TAGS = ["find yellow buoy", "pass through", "surface", "clear memory", "skip"]
POLICY = DecisionPolicy("thesis", 0.8, 50.0, "skip", confirm_tags=frozenset({"clear memory"}))


def case(target: str, predicted: str, oc: float, src: float = 100.0, similarity: float = 0.9) -> ExampleResult:
    return ExampleResult(
        "b", "classic", "cmd", False, target, predicted, oc=oc, src=src, cs=0.8 * oc + 0.2 * src, similarity=similarity
    )


def cases() -> list[ExampleResult]:
    return [
        case("surface", "surface", 100),  # right, runs
        case("surface", "surface", 20),  # right, asks (CS 36)
        case("surface", "pass through", 100),  # confident error
        case("surface", "pass through", 10),  # wrong, asks
        case("skip", "clear memory", 100, similarity=0.2),  # out of domain, runs (asks only right before it runs)
        case("skip", "skip", 30),  # out of domain, skipped
    ]


def test_counts_of_the_trust_issue() -> None:
    decided = [with_decision(r, POLICY, TAGS) for r in cases()]
    assert [r.decision for r in decided] == ["execute", "clarify", "execute", "clarify", "execute", "skip"]
    assert decided[4].decision_reasons == ("confirm_always",)
    summary = summarise_decisions(decided, POLICY, TAGS)
    assert summary.counts == {"execute": 3, "clarify": 2, "skip": 1}
    assert (summary.in_domain, summary.out_of_domain) == (4, 2)
    assert summary.confident_errors == 1 and summary.confident_error_rate == pytest.approx(0.25)
    assert summary.out_of_domain_executed == 1 and summary.out_of_domain_executed_rate == pytest.approx(0.5)
    # Right plans: the two surfaces and the skip; one surface asks.
    assert summary.correct_to_clarification == 1
    assert summary.correct_to_clarification_rate == pytest.approx(1 / 3)
    assert summary.reasons["low_confidence"] == 2


def test_risk_coverage_runs_the_same_rule_at_each_threshold() -> None:
    points = {p.threshold: p for p in risk_coverage(cases(), POLICY, TAGS, thresholds=[0, 50, 100])}
    assert (points[0].executed, points[0].coverage, points[0].accuracy) == (5, pytest.approx(5 / 6), 0.4)
    assert (points[50].executed, points[50].accuracy) == (3, pytest.approx(1 / 3))
    assert (points[100].executed, points[100].accuracy) == (3, pytest.approx(1 / 3))
    novel = DecisionPolicy("thesis", 0.8, 50.0, "skip", novelty_limit=0.5)
    assert risk_coverage(cases(), novel, TAGS, thresholds=[50])[0].executed == 2  # the novel case asks


def test_report_json_and_markdown_carry_the_decisions(tmp_path: Path) -> None:
    report = build_report("toy", "hand-made", cases(), TAGS, threshold=50, policy=POLICY)
    written = write_report(report, tmp_path)
    data = json.loads(written.json.read_text())
    assert all(r["decision"] in {"execute", "clarify", "skip"} for r in data["results"])
    assert data["decisions"]["confident_errors"] == 1
    assert data["decisions"]["out_of_domain_executed"] == 1
    assert data["decisions"]["risk_coverage"][0]["threshold"] == 0.0
    text = render_markdown(report)
    assert "## DECISIONS" in text
    assert "| confident errors (in-domain wrong plans decided execute) | 1 | 25.0% of 4 in-domain |" in text
    assert "| 50 (in use) | 3 | 50.0% | 33.3% |" in text


def test_without_a_policy_nothing_is_decided() -> None:
    report = build_report("toy", "hand-made", cases(), TAGS)
    assert report.decisions is None and all(r.decision is None for r in report.results)
