"""Tests of the hull_inspector plugin: the spec validates and the leaf ticks to success."""

from __future__ import annotations

from pathlib import Path

import py_trees

from mmframework.spec import load_spec

SPEC = Path(__file__).resolve().parents[1] / "src" / "hull_inspector" / "vehicle.yaml"


def test_spec_validates() -> None:
    spec = load_spec(SPEC)
    assert spec.vehicle.name == "hull_inspector"
    assert "skip" in spec.tags


def test_hold_position_succeeds_after_its_ticks() -> None:
    from hull_inspector.behaviours import HoldPosition

    leaf = HoldPosition(name="hold", ticks=3)
    statuses = []
    for _ in range(3):
        leaf.tick_once()
        statuses.append(leaf.status)
    assert statuses == [py_trees.common.Status.RUNNING, py_trees.common.Status.RUNNING,
                        py_trees.common.Status.SUCCESS]
