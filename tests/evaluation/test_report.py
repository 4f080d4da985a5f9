"""The report: thesis form in Markdown, JSON-ready dictionary, PNG figures."""

from __future__ import annotations

import json
from pathlib import Path

from mmframework.evaluation import write_report
from mmframework.evaluation.metrics import ExampleResult
from mmframework.evaluation.report import build_report, render_markdown, report_to_dict
from mmframework.planner.plan import Plan

TAGS = ["find yellow buoy", "pass through", "surface", "skip"]


def results() -> list[ExampleResult]:
    gate = "find yellow buoy, pass through"
    return [
        ExampleResult(
            "gate", "classic", "cross", True, gate, gate, gate, "find yellow buoy, pass thru", 0.1, 100, 100, 100
        ),
        ExampleResult(
            "gate",
            "clarification",
            "cross",
            True,
            gate,
            "pass through",
            "pass through",
            "pass through",
            2.0,
            40,
            100,
            52,
        ),
        ExampleResult("surface", "classic", "up", False, "surface", "surface", "surface", "surface", 0.01, 100, 50, 90),
    ]


def test_plan_label() -> None:
    assert Plan.parse("find yellow buoy, pass through").label() == "Plan: 1. find yellow buoy 2. pass through"


def test_markdown_has_the_thesis_sections() -> None:
    report = build_report("toy", "hand-made", results(), TAGS, threshold=50, target_error=0.0)
    text = render_markdown(report)
    for heading in (
        "DETAILED METRICS REPORT",
        "LOSS METRICS",
        "TOKEN ACCURACY METRICS",
        "SEQUENCE ACCURACY METRICS",
        "CONTEXT-DEPENDENT VS CONTEXT-FREE",
        "ACCURACY PER BATCH",
        "CONFUSION",
        "CONFIDENCE CALIBRATION",
    ):
        assert heading in text, heading
    assert "Perfect matches (seq_acc = 1.0): 2/3" in text
    assert "Mean loss: 0.703333" in text
    assert "invented tags: constrained 0, unconstrained 1" in text
    assert "| context-dependent | 2 | 1 | 0.5000 |" in text
    assert "Plan: 1. pass through x1" in text
    assert "Suggested threshold for target error 0.0%: 90.0" in text


def test_loss_is_na_when_the_backend_cannot_score() -> None:
    plain = [ExampleResult("s", "classic", "up", False, "surface", "surface")]
    report = build_report("toy", "x", plain, TAGS)
    assert report.loss is None and report.calibration is None
    text = render_markdown(report)
    assert "Loss: n/a" in text and "invented tags: constrained not run, unconstrained not run" in text


def test_json_and_figures_are_written(tmp_path: Path) -> None:
    report = build_report("toy", "hand-made", results(), TAGS)
    written = write_report(report, tmp_path)
    data = json.loads(written.json.read_text())
    assert data == json.loads(json.dumps(report_to_dict(report)))
    assert data["accuracy"] == 2 / 3
    assert {"expected", "predicted", "cells"} == set(data["confusion"])
    assert sorted(p.name for p in written.figures) == ["batches.png", "calibration.png", "confidence.png"]
    for figure in written.figures:
        assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
