"""Builder rules on a toy spec: batch grouping, states, corrections, failure/repeat batches, plugin cases."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

import mmframework
from mmframework.dataset import build_dataset, write_dataset
from mmframework.errors import DatasetError
from mmframework.plugins import PluginHost
from mmframework.spec import VehicleSpec, load_spec

from .conftest import TOY, write_spec


def _spec(tmp_path: Path, **dataset: Any) -> VehicleSpec:
    return load_spec(write_spec(tmp_path, **dataset))


def test_batch_sizes_and_test_sizes(toy_spec: VehicleSpec) -> None:
    dataset = build_dataset(toy_spec)
    assert dataset.stats.patterns == {"find buoy, pass gate": 20, "pass gate": 20, "surface": 10}
    assert dataset.stats.test_patterns == {"find buoy, pass gate": 2, "pass gate": 2, "surface": 1}
    assert dataset.stats.prompt_types == {"clarification": 6 + 6 + 3, "classic": 14 + 14 + 7}
    assert sum(dataset.stats.self_reflection.values()) == 3 * 5


def test_states_follow_assignments_and_constraints(toy_spec: VehicleSpec) -> None:
    dataset = build_dataset(toy_spec)
    records = [*dataset.train, *dataset.val, *dataset.test]
    assert {r.memory["buoys"] for r in records if r.batch_id == "gate_find"} == {0, 1}
    # "buoys < 2 or lights": two buoys only with the lights on.
    assert {r.memory["lights"] for r in records if r.batch_id == "gate_pass"} == {True}
    assert {r.memory["buoys"] for r in records if r.batch_id == "up"} == {0, 1, 2}


def test_sibling_states_are_excluded(tmp_path: Path) -> None:
    plans = [dict(TOY["dataset"]["plans"][0], memory=[{}]), *TOY["dataset"]["plans"][1:]]
    dataset = build_dataset(_spec(tmp_path, plans=plans))
    # gate_find takes any state but the special case of gate_pass (2 buoys), which keeps its own.
    assert {r.memory["buoys"] for r in dataset.train if r.batch_id == "gate_find"} == {0, 1}
    assert {r.memory["buoys"] for r in dataset.train if r.batch_id == "gate_pass"} == {2}


def test_the_same_states_for_two_plans_are_an_error(tmp_path: Path) -> None:
    plans = [dict(TOY["dataset"]["plans"][0], memory=[{"buoys": 2}]), *TOY["dataset"]["plans"][1:]]
    with pytest.raises(DatasetError, match=r"^dataset\.plans\.0\.memory\.0: no memory state satisfies"):
        build_dataset(_spec(tmp_path, plans=plans))


def test_derived_corrections(toy_spec: VehicleSpec) -> None:
    dataset = build_dataset(toy_spec)
    corrections = [
        r
        for r in (*dataset.train, *dataset.val)
        if r.prompt_type == "clarification" and ", ".join(r.previous_response or ()) != r.target
    ]
    gate = [r for r in corrections if r.batch_id == "gate_find"]
    assert gate and all(r.previous_response == ("pass gate",) for r in gate)
    assert all(f"{r.memory['buoys']} of 2 buoys found." in (r.clarification or "") for r in gate)
    up = [r for r in corrections if r.batch_id == "up"]
    assert up and all(r.previous_response in {("find buoy", "pass gate"), ("pass gate",)} for r in up)
    variations = toy_spec.dataset.requests["up"].train
    assert all(any(v in (r.clarification or "") for v in variations) for r in up)


def test_plans_with_the_same_output_share_a_batch(tmp_path: Path) -> None:
    requests = {**TOY["dataset"]["requests"], "rise": {"train": ["rise", "float up"], "test": ["ascend slowly"]}}
    plans = [*TOY["dataset"]["plans"], {"id": "rise", "request": "rise", "plan": ["surface"], "examples": 10}]
    dataset = build_dataset(_spec(tmp_path, requests=requests, plans=plans))
    surface = [
        r for r in (*dataset.train, *dataset.val) if r.target == "surface" and r.prompt_type != "self_reflection"
    ]
    assert len(surface) == 10
    assert {r.batch_id for r in surface} == {"up"}
    assert {r.command for r in surface} & {"rise", "float up"} and {r.command for r in surface} & {"surface", "go up"}


def test_failure_and_repeat_batches(tmp_path: Path) -> None:
    plans = [
        *TOY["dataset"]["plans"],
        {
            "id": "replan",
            "request": "gate",
            "plan": ["find buoy", "find buoy", "pass gate"],
            "prompt_type": "failure",
            "memory": [{"buoys": 0}],
            "failure": {
                "task": "find buoy",
                "events": ["Survey started.", "Buoy NOT found."],
                "remaining": ["pass gate"],
                "previous_response": ["find buoy", "pass gate"],
            },
        },
        {
            "id": "again",
            "request": "up",
            "plan": ["skip"],
            "prompt_type": "repeat",
            "repeat": ["no", "no, skip it"],
            "repeat_previous": ["surface"],
        },
    ]
    dataset = build_dataset(_spec(tmp_path, plans=plans))
    replan = [r for r in dataset.train + dataset.val if r.batch_id == "replan" and r.prompt_type != "self_reflection"]
    assert sorted({r.prompt_type for r in replan}) == ["clarification", "failure"]
    failure = next(r for r in replan if r.prompt_type == "failure")
    assert failure.to_dict()["failure"] == {
        "task": "find buoy",
        "events": ["Survey started.", "Buoy NOT found."],
        "remaining": ["pass gate"],
    }
    assert failure.previous_response == ("find buoy", "pass gate")
    assert "Failure context: Task 'find buoy' failed.\nSurvey started. | Buoy NOT found.\n" in failure.prompt
    again = next(r for r in dataset.train + dataset.val if r.batch_id == "again" and r.prompt_type == "repeat")
    assert again.previous_response == ("surface",) and again.repeat in {"no", "no, skip it"}
    assert "Previous response: surface\nRepeat mission: " in again.prompt
    reflection = next(
        r for r in dataset.train + dataset.val if r.batch_id == "replan" and r.prompt_type == "self_reflection"
    )
    assert "Failure context:" in reflection.prompt


def test_clarifications_come_from_classic_entries(tmp_path: Path) -> None:
    # "skip" mixes a classic entry with a repeat entry of another request ("no" to surfacing again). A
    # clarification prompt has no repeat answer, so one built on the repeat entry would teach skip for a
    # plain "surface" command; the manager only clarifies classic prompts.
    requests = {**TOY["dataset"]["requests"], "nonsense": {"train": ["bake a cake", "sing"], "test": ["dance"]}}
    plans = [
        *TOY["dataset"]["plans"],
        {"id": "skip", "request": "nonsense", "plan": ["skip"]},
        {
            "id": "up_again_no",
            "request": "up",
            "plan": ["skip"],
            "prompt_type": "repeat",
            "repeat": ["no"],
            "repeat_previous": ["surface"],
        },
        {
            "id": "replan",
            "request": "gate",
            "plan": ["find buoy", "find buoy", "pass gate"],
            "prompt_type": "failure",
            "memory": [{"buoys": 0}],
            "failure": {"task": "find buoy", "events": ["Buoy NOT found."], "remaining": ["pass gate"]},
        },
    ]
    dataset = build_dataset(_spec(tmp_path, requests=requests, plans=plans))
    records = [*dataset.train, *dataset.val, *dataset.test]
    skip = [r for r in records if r.batch_id == "skip" and r.prompt_type != "self_reflection"]
    assert {r.prompt_type for r in skip} == {"classic", "clarification", "repeat"}
    nonsense = {"bake a cake", "sing", "dance"}
    assert all(r.command in nonsense for r in skip if r.prompt_type in {"classic", "clarification"})
    corrections = [r for r in skip if r.prompt_type == "clarification" and r.previous_response != ("skip",)]
    assert corrections and all("surface" not in (r.clarification or "") for r in corrections)
    # A batch without a classic entry only confirms: its clarification prompts lose the failure context.
    replan = [r for r in records if r.batch_id == "replan" and r.prompt_type == "clarification"]
    assert replan and all(r.previous_response == ("find buoy", "find buoy", "pass gate") for r in replan)


def test_each_classic_entry_gets_confirmations_and_corrections(tmp_path: Path) -> None:
    # Two requests with the same plan share a batch. Clarifications alternate confirm / correct, so
    # picking the entry by the same counter would give all confirmations to one and all corrections to the other.
    requests = {
        **TOY["dataset"]["requests"],
        "nonsense": {"train": ["bake a cake", "sing"], "test": ["dance"]},
        "weather": {"train": ["how is the weather", "will it rain"], "test": ["is it sunny"]},
    }
    plans = [
        *TOY["dataset"]["plans"],
        {"id": "skip", "request": "nonsense", "plan": ["skip"]},
        {"id": "skip_weather", "request": "weather", "plan": ["skip"]},
    ]
    dataset = build_dataset(_spec(tmp_path, requests=requests, plans=plans))
    clarifications = [
        r for r in dataset.train + dataset.val if r.batch_id == "skip" and r.prompt_type == "clarification"
    ]
    for commands in (requests["nonsense"]["train"], requests["weather"]["train"]):
        own = [r for r in clarifications if r.command in commands]
        kinds = {"confirm" if r.previous_response == ("skip",) else "correct" for r in own}
        assert kinds == {"confirm", "correct"}, commands


class _Examples:
    """A local plugin that adds test-file cases to the training set."""

    def __init__(self, cases: list[dict[str, Any]]) -> None:
        self.cases = cases

    @mmframework.hookimpl
    def mmf_build_extra_examples(self, spec: VehicleSpec, seed: int) -> list[dict[str, Any]]:
        return self.cases


def _host(cases: list[dict[str, Any]]) -> PluginHost:
    host = PluginHost().load(entry_points=False)
    host.pm.register(_Examples(cases), name="examples")
    return host


def test_plugin_cases_join_train_and_validation(toy_spec: VehicleSpec) -> None:
    cases: list[dict[str, Any]] = [
        {"command": "pass the gate quickly", "memory": {"buoys": 2, "lights": True}, "expected": ["pass gate"]},
        {"command": "switch the lights on", "expected": ["skip"]},
    ]
    dataset = build_dataset(_host(cases).vehicle_for(toy_spec))
    extra = [r for r in (*dataset.train, *dataset.val) if r.batch_id.startswith("extra")]
    assert sorted(r.batch_id for r in extra) == ["extra", "extra:gate_pass"]
    assert dataset.stats.extra == 2
    assert dataset.stats.patterns["pass gate"] == 20
    gate = next(r for r in extra if r.batch_id == "extra:gate_pass")
    assert "Current knowledge: 2 of 2 buoys found.\n" in gate.prompt and gate.context_dependent


def test_bad_plugin_case_is_reported(toy_spec: VehicleSpec) -> None:
    with pytest.raises(DatasetError, match=r"build_extra_examples: case 0: expected\.0: unknown tag 'fly'"):
        build_dataset(_host([{"command": "fly", "expected": ["fly"]}]).vehicle_for(toy_spec))


def test_single_plan_spec_still_has_wrong_reflections(tmp_path: Path) -> None:
    spec = _spec(tmp_path, plans=[TOY["dataset"]["plans"][2]])
    dataset = build_dataset(spec)
    wrong = [r for r in dataset.train + dataset.val if r.prompt_type == "self_reflection" and r.target != "1.0"]
    assert wrong and all(r.reflected_plan != ("surface",) for r in wrong)


def test_write_failure_leaves_nothing(toy_spec: VehicleSpec, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    dataset = build_dataset(toy_spec)

    def broken(records: object) -> str:
        raise OSError("disk full")

    monkeypatch.setattr("mmframework.dataset.writer.to_jsonl", broken)
    with pytest.raises(DatasetError, match="disk full"):
        write_dataset(dataset, tmp_path / "out")
    assert list(tmp_path.iterdir()) == [tmp_path / "toy.yaml"]


def test_files_do_not_depend_on_the_hash_seed(tmp_path: Path) -> None:
    # No set or dict-order dependence: another PYTHONHASHSEED gives the same bytes.
    import os
    import subprocess
    import sys

    spec = write_spec(tmp_path)
    code = (
        "import sys; from mmframework.dataset import build_dataset; from mmframework.spec import load_spec; "
        "print(build_dataset(load_spec(sys.argv[1])).stats.sha256)"
    )
    digests = {
        subprocess.run(
            [sys.executable, "-c", code, str(spec)],
            check=True,
            capture_output=True,
            text=True,
            env={**os.environ, "PYTHONHASHSEED": seed},
        ).stdout
        for seed in ("1", "2")
    }
    assert len(digests) == 1
    assert digests == {build_dataset(load_spec(spec)).stats.sha256 + "\n"}
