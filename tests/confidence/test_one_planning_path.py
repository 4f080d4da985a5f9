"""`mmf evaluate` plans as the manager does: the same prompt, plan and scores through ``ModelPlanner``."""

from __future__ import annotations

from mmframework.dataset import Case
from mmframework.evaluation.runner import evaluate_items, items_from_cases
from mmframework.memory import MissionMemory
from mmframework.planning import ModelPlanner, PlanRequest
from mmframework.plugins import PluginHost
from mmframework.spec.models import VehicleSpec
from mmframework.testing.lookup import LookupPlanner


def test_the_evaluation_plans_and_scores_as_a_session_does(toy_spec: VehicleSpec, host: PluginHost) -> None:
    vehicle = host.vehicle_for(toy_spec)
    # Variants not listed plan "surface": OC is the share of variants that kept the command's own words.
    model = LookupPlanner(
        plans={"cross the gate": "pass through", "catch the ring": "catch ring"},
        reflections={"cross the gate": "1.0"},
        default_plan="surface",
        default_reflection="0.5",
    )
    cases = [
        Case("cross the gate", ("pass through",), {"buoys_found": 2}),
        Case("catch the ring", ("catch ring",), {"ring_caught": False}),
        Case("go up to the surface", ("surface",)),
    ]
    items = items_from_cases(vehicle, cases)
    results = evaluate_items(vehicle, model, items, unconstrained=False, seed=0)
    for case, item, result in zip(cases, items, results, strict=True):
        # seed -1: the manager advances its seed before a scored plan, so this one scores with seed 0
        planned = ModelPlanner(vehicle, model, seed=-1).plan(
            MissionMemory(toy_spec, case.memory), PlanRequest(case.command), score=True
        )
        assert planned.prompt == item.prompt
        assert (planned.text, planned.oc, planned.src, planned.cs) == (
            result.predicted,
            result.oc,
            result.src,
            result.cs,
        )
    assert {r.predicted for r in results} == {"pass through", "catch ring", "surface"}
    assert len({r.oc for r in results}) > 1  # the figures compared are not all alike
