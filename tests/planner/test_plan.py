"""``Plan``: the one rule that reads a plan string, and what a plan answers."""

from __future__ import annotations

import json

from mmframework.planner.plan import Plan


def test_a_plan_string_is_read_one_way() -> None:
    assert Plan.parse("find yellow buoy, pass through").tags == ("find yellow buoy", "pass through")
    assert Plan.parse(" find   yellow buoy,,pass through , ").text == "find yellow buoy, pass through"
    assert Plan.parse("").tags == () and Plan.parse(" , ").text == ""


def test_plans_are_equal_when_their_tags_are() -> None:
    assert Plan.parse("surface,pass through") == Plan.parse("surface, pass through")
    assert Plan.parse("surface, pass through") != Plan.parse("pass through, surface")
    assert Plan.parse(Plan(("a", "b")).text) == Plan(("a", "b"))  # text and parse round-trip


def test_unknown_tags_and_the_thesis_label() -> None:
    plan = Plan.parse("survey, fly away, survey")
    assert plan.unknown(["survey"]) == ("fly away",)
    assert Plan.parse("find yellow buoy, pass through").label() == "Plan: 1. find yellow buoy 2. pass through"
    assert str(plan) == plan.text


def test_confidence_and_outcomes_serialise_their_plans_as_text() -> None:
    from mmframework.confidence.scorer import Confidence
    from mmframework.planning import PlanOutcome

    conf = Confidence(50.0, 60.0, 52.0, 0.8, 50.0, Plan.parse("surface"), oc_plans=(Plan.parse("a, b"),))
    assert json.loads(json.dumps(conf.as_dict()))["oc_plans"] == ["a, b"]
    outcome = PlanOutcome("prompt", Plan.parse("surface, survey"), ("survey",), cs=52.0)
    assert json.loads(json.dumps(outcome.to_dict()))["tags"] == ["surface", "survey"]
