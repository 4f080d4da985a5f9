"""build_prompt: context from the host hook or the keyword filter, operations from spec and host."""

from __future__ import annotations

from typing import Any

import pytest

import mmframework
from mmframework.memory import MissionMemory
from mmframework.plugins import PluginHost
from mmframework.prompts import (
    Clarification,
    FailureContext,
    RepeatAnswer,
    available_operations,
    build_prompt,
    classic_prompt,
    prompt_context,
)
from mmframework.spec import VehicleSpec
from mmframework.spec.models import Operation


def _knowledge(prompt: str) -> str:
    return prompt.splitlines()[1]


def test_keyword_filter_selects_the_context(toy_spec: VehicleSpec) -> None:
    memory = {"buoys": 1, "target": True}
    assert _knowledge(build_prompt(toy_spec, memory, "cross the gate")) == "Current knowledge: 1 of 2 buoys found."
    assert _knowledge(build_prompt(toy_spec, memory, "reach the TARGET")) == "Current knowledge: Target acquired."
    assert _knowledge(build_prompt(toy_spec, memory, "surface")) == "Current knowledge: nothing relevant"


def test_filter_switch_puts_every_field_in_the_context(toy_spec: VehicleSpec) -> None:
    prompt = build_prompt(toy_spec, MissionMemory(toy_spec), "surface", filtering=False)
    assert _knowledge(prompt) == "Current knowledge: 0 of 2 buoys found. Target not acquired."


def test_build_prompt_matches_the_per_type_function(toy_spec: VehicleSpec) -> None:
    expected = classic_prompt(toy_spec, toy_spec.tags, ["0 of 2 buoys found"], "cross the gate")
    assert build_prompt(toy_spec, {}, "cross the gate") == expected


@pytest.mark.parametrize(
    ("kind", "inputs", "message"),
    [
        ("clarification", {}, "a 'clarification' prompt needs 'clarification'"),
        ("classic", {"failure": FailureContext("skip", [])}, "a 'classic' prompt takes no 'failure'"),
        ("failure", {"repeat": RepeatAnswer(["skip"], "yes")}, "a 'failure' prompt needs 'failure'"),
        ("repeat", {"clarification": Clarification(["skip"], "yes")}, "a 'repeat' prompt takes no 'clarification'"),
        ("self_reflection", {}, "unknown prompt kind 'self_reflection'"),
    ],
)
def test_inputs_must_match_the_kind(toy_spec: VehicleSpec, kind: Any, inputs: dict[str, Any], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        build_prompt(toy_spec, {}, "go", kind=kind, **inputs)


class _Plugin:
    """A local plugin supplying an operation and its own context sentences."""

    @mmframework.hookimpl
    def mmf_extra_operations(self, spec: VehicleSpec) -> list[Operation]:
        return [
            Operation(tag="move around red buoy", description="moves around the red buoy"),
            Operation(tag="skip", description="duplicate of a spec tag"),
        ]

    @mmframework.hookimpl
    def mmf_render_memory_context(self, spec: VehicleSpec, memory: MissionMemory, command: str) -> list[str] | None:
        return None if "plain" in command else [f"Buoys: {memory['buoys']}"]


def _host_with_plugin() -> PluginHost:
    host = PluginHost().load(entry_points=False)
    host.pm.register(_Plugin(), name="local")
    return host


def test_host_supplies_operations_and_context(toy_spec: VehicleSpec) -> None:
    host = _host_with_plugin()
    assert available_operations(host.vehicle_for(toy_spec)) == [
        "find buoy",
        "pass gate",
        "skip",
        "move around red buoy",
    ]
    prompt = build_prompt(host.vehicle_for(toy_spec), {"buoys": 2}, "cross the gate")
    assert prompt.splitlines()[:2] == [
        "Available operations: find buoy, pass gate, skip, move around red buoy",
        "Current knowledge: Buoys: 2.",
    ]


def test_host_returning_none_falls_back_to_the_filter(toy_spec: VehicleSpec) -> None:
    host = _host_with_plugin()
    assert prompt_context(host.vehicle_for(toy_spec), {"buoys": 2}, "plain gate") == ["2 of 2 buoys found"]
