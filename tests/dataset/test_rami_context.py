"""The RAMI PoC memory renders and filters as thesis 5.1.2 describes, for every state of the 7.1 table."""

from __future__ import annotations

from typing import Any

import pytest

from mmframework.memory import MissionMemory, selected_fields
from mmframework.prompts import build_prompt
from mmframework.spec import VehicleSpec

PIPELINE = ["pipeline_found", "damaged_pipe_found", "valve_closed", "ring"]
MAIN_PIPE = ["main_pipe_found", "main_pipe_markers_found"]

# (request wording, memory state of the table, fields its keywords select, expected context sentences)
TABLE: list[tuple[str, dict[str, Any], list[str], list[str]]] = [
    ("reach the waypoint", {"target_acquired": False}, ["target_acquired"], ["Target not acquired"]),
    ("reach the waypoint", {"target_acquired": True}, ["target_acquired"], ["Target acquired"]),
    ("cross the gate", {"yellow_buoys": 0}, ["yellow_buoys"], ["0 of 2 yellow buoys: gate not found"]),
    ("cross the gate", {"yellow_buoys": 1}, ["yellow_buoys"], ["1 of 2 yellow buoys: gate partial"]),
    ("cross the gate", {"yellow_buoys": 2}, ["yellow_buoys"], ["2 of 2 yellow buoys: gate found"]),
    (
        "find the gate buoys",
        {"yellow_buoys": 0},
        ["yellow_buoys", "potential_buoys"],
        ["0 of 2 yellow buoys: gate not found", "No potential buoys detected in the buoy area"],
    ),
    (
        "find the gate buoys",
        {"yellow_buoys": 1, "potential_buoys": True},
        ["yellow_buoys", "potential_buoys"],
        ["1 of 2 yellow buoys: gate partial", "Potential buoys detected in the buoy area"],
    ),
    ("generic survey", {}, ["potential_buoys"], ["No potential buoys detected in the buoy area"]),
    (
        "map the buoy area",
        {"potential_buoys": True},
        ["yellow_buoys", "potential_buoys"],
        ["0 of 2 yellow buoys: gate not found", "Potential buoys detected in the buoy area"],
    ),
    (
        "map the buoy area",
        {"potential_buoys": False, "yellow_buoys": 2},
        ["yellow_buoys", "potential_buoys"],
        ["2 of 2 yellow buoys: gate found", "No potential buoys detected in the buoy area"],
    ),
    ("find the pipeline", {}, PIPELINE, ["Pipeline not found"]),
    (
        "check the pipes for damage",
        {"pipeline_found": True},
        PIPELINE + MAIN_PIPE,
        ["Pipeline found", "Main pipe not found"],
    ),
    (
        "check the pipes for damage",
        {"pipeline_found": False},
        PIPELINE + MAIN_PIPE,
        ["Pipeline not found", "Main pipe not found"],
    ),
    (
        "close the valve",
        {"pipeline_found": True, "damaged_pipe_found": True},
        PIPELINE,
        ["Pipeline found", "Damaged pipe found", "Valve not closed", "Ring untouched"],
    ),
    ("close the valve", {"pipeline_found": False}, PIPELINE, ["Pipeline not found"]),
    (
        "catch the ring",
        {"pipeline_found": True, "damaged_pipe_found": True, "valve_closed": True},
        PIPELINE,
        ["Pipeline found", "Damaged pipe found", "Valve closed", "Ring untouched"],
    ),
    ("catch the ring", {"pipeline_found": False}, PIPELINE, ["Pipeline not found"]),
    (
        "bring the ring up",
        {"pipeline_found": True, "damaged_pipe_found": True, "ring": "touched"},
        PIPELINE,
        ["Pipeline found", "Damaged pipe found", "Valve not closed", "Ring touched"],
    ),
    ("surface", {"pipeline_found": True, "yellow_buoys": 2}, [], []),
    (
        "check the main pipe",
        {"main_pipe_found": True, "main_pipe_markers_found": True},
        PIPELINE + MAIN_PIPE,
        ["Pipeline not found", "Main pipe found", "Main pipe markers found"],
    ),
    (
        "check the main pipe",
        {"main_pipe_found": True},
        PIPELINE + MAIN_PIPE,
        ["Pipeline not found", "Main pipe found", "No main pipe markers found"],
    ),
    ("clear memory", {"target_acquired": True}, [], []),
]


def _knowledge(prompt: str) -> str:
    line = prompt.splitlines()[1]
    assert line.startswith("Current knowledge: ")
    return line.removeprefix("Current knowledge: ")


@pytest.mark.parametrize(("command", "state", "fields", "sentences"), TABLE, ids=[f"{c}-{s}" for c, s, _, _ in TABLE])
def test_context_holds_exactly_the_selected_fields(
    rami_spec: VehicleSpec, command: str, state: dict[str, Any], fields: list[str], sentences: list[str]
) -> None:
    memory = MissionMemory(rami_spec, state)
    assert selected_fields(rami_spec, command) == [f.name for f in rami_spec.memory if f.name in fields]
    expected = " ".join(s + "." for s in sentences) if sentences else "nothing relevant"
    assert _knowledge(build_prompt(rami_spec, memory, command)) == expected


def test_filter_off_shows_every_sentence(rami_spec: VehicleSpec) -> None:
    memory = MissionMemory(rami_spec, {"pipeline_found": True, "damaged_pipe_found": True})
    assert _knowledge(build_prompt(rami_spec, memory, "surface", filtering=False)) == (
        "Target not acquired. 0 of 2 yellow buoys: gate not found. No potential buoys detected in the buoy area. "
        "Pipeline found. Damaged pipe found. Valve not closed. Ring untouched. Main pipe not found."
    )


def test_every_variation_shows_the_fields_its_plan_depends_on(rami_spec: VehicleSpec) -> None:
    # Otherwise two prompts of a context-dependent request could look the same but expect different plans.
    for name, variations in rami_spec.dataset.requests.items():
        plans = [p for p in rami_spec.dataset.plans if p.request == name]
        if len({tuple(p.plan) for p in plans}) < 2:
            continue
        deciding = {field for p in plans for state in p.memory for field in state}
        for command in (*variations.train, *variations.test):
            missing = deciding - set(selected_fields(rami_spec, command))
            assert not missing, f"{name}: {command!r} does not select {sorted(missing)}"


def test_synonyms_never_change_the_selected_fields(rami_spec: VehicleSpec) -> None:
    for word, alternatives in rami_spec.confidence.synonyms.items():
        for alternative in alternatives:
            assert selected_fields(rami_spec, alternative) == selected_fields(rami_spec, word), (word, alternative)
    for filler in rami_spec.confidence.fillers:
        assert selected_fields(rami_spec, filler) == [], filler


def test_variation_counts(rami_spec: VehicleSpec) -> None:
    for name, variations in rami_spec.dataset.requests.items():
        assert len(variations.train) >= 15, name
        assert len(variations.test) >= 10, name
        assert len(set(variations.train)) == len(variations.train), name
        assert not set(variations.train) & set(variations.test), name
