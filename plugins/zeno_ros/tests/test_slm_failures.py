"""The failure prompts of vehicle.yaml hold the events the Zeno trees really log: replay each recorded
situation in the simulator and compare, so a changed behaviour, tree or simulator cannot drift silently."""

from __future__ import annotations

import pytest
from zeno_ros.experiment.failures import SITUATIONS, record_failure

from mmframework.plugins import PluginHost
from mmframework.spec.models import DatasetPlan, VehicleSpec


def failure_plans(spec: VehicleSpec) -> list[DatasetPlan]:
    return [p for p in spec.dataset.plans if p.prompt_type == "failure"]


@pytest.mark.parametrize(("before", "command"), SITUATIONS, ids=lambda x: "|".join(map(str, x)) or "start")
def test_recorded_failure_matches_the_spec(
    plugin_host: PluginHost, spec: VehicleSpec, before: tuple[tuple[str, ...], ...], command: tuple[str, ...]
) -> None:
    case = record_failure(plugin_host, before, command)
    matching = [p for p in failure_plans(spec) if p.failure is not None and case.memory in p.memory]
    matching = [p for p in matching if p.failure is not None and p.failure.task == case.task]
    assert len(matching) == 1, f"no single failure plan for memory {case.memory} and task {case.task}"
    failure = matching[0].failure
    assert failure is not None
    assert tuple(failure.events) == case.events
    assert tuple(failure.remaining) == case.remaining
    assert tuple(failure.previous_response) == command


def test_every_failure_memory_state_is_recorded(plugin_host: PluginHost, spec: VehicleSpec) -> None:
    cases = [record_failure(plugin_host, b, c) for b, c in SITUATIONS]
    recorded = {(case.task, str(case.memory)) for case in cases}
    for plan in failure_plans(spec):
        assert plan.failure is not None
        for state in plan.memory:
            assert (plan.failure.task, str(state)) in recorded, f"{plan.id}: memory {state} is never recorded"


def test_plan_b_follows_each_failure(spec: VehicleSpec) -> None:
    plan_b = {"map buoy area A": ["map buoy area B"], "make move black A": ["make move B"]}
    for plan in failure_plans(spec):
        assert plan.failure is not None
        assert plan.plan == plan_b[plan.failure.task]


def test_record_failure_refuses_a_mission_that_succeeds(plugin_host: PluginHost) -> None:
    with pytest.raises(AssertionError, match="did not fail"):
        record_failure(plugin_host, (), ("go to received goal",))
