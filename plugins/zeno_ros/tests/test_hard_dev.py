"""The hard development set: a valid test file, every classic request group, unseen by training and test."""

from __future__ import annotations

from importlib.resources import as_file, files

from mmframework.confidence.paraphrase import normalise_command
from mmframework.dataset import Case, read_test_file
from mmframework.plugins import PluginHost
from mmframework.spec.mirrors import training_variations
from mmframework.spec.models import VehicleSpec


def hard_dev_cases(spec: VehicleSpec, host: PluginHost) -> list[Case]:
    with as_file(files("zeno_ros") / "hard_dev.jsonl") as path:
        return read_test_file(path, spec, host=host)


def test_every_classic_request_group_has_hard_commands(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    cases = hard_dev_cases(spec, plugin_host)
    classic = [entry for entry in spec.dataset.plans if entry.prompt_type == "classic"]
    per_plan = {tuple(entry.plan): 0 for entry in classic}
    for case in cases:
        assert case.prompt_type == "classic"
        per_plan[tuple(case.expected)] += 1  # a KeyError names a plan no classic entry has
    assert len(per_plan) == 17  # thesis 7.2's output patterns
    assert min(per_plan.values()) >= 15, per_plan


def test_hard_commands_are_neither_training_nor_test_phrasings(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    """Choosing by this set stays honest only while training never sees it and it never copies the test set."""
    seen = {normalise_command(text) for texts in training_variations(spec).values() for text in texts}
    seen |= {normalise_command(text) for group in spec.dataset.requests.values() for text in group.test}
    commands = [normalise_command(case.command) for case in hard_dev_cases(spec, plugin_host)]
    assert len(set(commands)) == len(commands)
    assert not seen & set(commands)


def test_each_case_holds_a_session_state_of_its_plan(spec: VehicleSpec, plugin_host: PluginHost) -> None:
    """The expected plan is right for the memory: each state is one its plan entry's dataset draws from."""
    states = {tuple(entry.plan): entry.memory for entry in spec.dataset.plans if entry.prompt_type == "classic"}
    for case in hard_dev_cases(spec, plugin_host):
        assert case.memory in states[tuple(case.expected)], case.command
