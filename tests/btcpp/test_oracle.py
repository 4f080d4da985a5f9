"""The export judged by the real BehaviorTree.CPP: it loads every tree, and ticks what py_trees ticked.

Each vehicle's tasks run in py_trees on its world while every leaf tick is recorded; mmf-btcpp-check (built
from BT.CPP's sources by `make setup-btcpp`) creates the same tags' trees from the exported XML with leaves
that replay those statuses, and BT.CPP's own control nodes decide the order of ticks and the outcome.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from btcpp_helpers import EXAMPLES, ROOT, VEHICLES, export_to, task_operations

from mmframework.bt.executor import Executor
from mmframework.plugins import PluginHost
from mmframework.spec.loader import load_spec, one_file_data
from mmframework.testing.btcpp import (
    CheckerError,
    TracedRun,
    TraceRecorder,
    compare,
    replay_on_btcpp,
    run_checker,
)

RAMI_SCENARIOS = ROOT / "plugins" / "rami_poc" / "src" / "rami_poc" / "scenarios"
HULL_SCENARIOS = EXAMPLES / "hull_inspector" / "src" / "hull_inspector" / "scenarios"
ZENO_SCENARIO = ROOT / "plugins" / "zeno_ros" / "src" / "zeno_ros" / "scenarios" / "default.yaml"


def _scripted_tags(script: Path) -> list[str]:
    steps = yaml.safe_load(script.read_text(encoding="utf-8"))["steps"]
    return [tag for step in steps for tag in step["expect"] if tag != "skip"]


def _run(host: PluginHost, vehicle: str, scenario: Path | None, tags: list[str]) -> list[TracedRun]:
    spec = host.load_vehicle(vehicle)
    recorder = TraceRecorder(Executor(host.vehicle_for(spec), host.vehicle_for(spec).make_world(scenario, 0)))
    return [recorder.run_task(tag) for tag in tags]


def _zeno_without_red_buoy_and_gate(folder: Path) -> Path:
    # No red buoy (the red moves fail), one gate buoy out of sensor reach (the gate fails).
    scenario = yaml.safe_load(ZENO_SCENARIO.read_text(encoding="utf-8"))
    scenario["buoys"] = [b for b in scenario["buoys"] if b["color"] != "red"]
    scenario["gate"] = [{"north": 12.0, "east": 8.5}, {"north": 21.5, "east": -21.5}]
    path = folder / "zeno_failing.yaml"
    path.write_text(yaml.safe_dump(scenario), encoding="utf-8")
    return path


@pytest.mark.parametrize("vehicle", VEHICLES)
def test_btcpp_creates_every_tree_with_its_ports(vehicle: str, host: PluginHost, checker: Path, tmp_path: Path) -> None:
    spec, xml = export_to(host, vehicle, tmp_path)
    created = {line.split("\t")[1]: line for line in run_checker(checker, xml).splitlines()}
    tags = [op.tag for op in task_operations(host, spec) if op.subtree is not None]
    assert set(created) == {*tags, *spec.behavior_trees}


def _sessions(host: PluginHost, folder: Path) -> dict[str, list[TracedRun]]:
    """Every tag of each vehicle, the scripted TBM-1 and hull sessions, and tasks that fail."""
    rami_tags = [op.tag for op in task_operations(host, host.load_vehicle("rami_poc")) if op.subtree]
    zeno_tags = [op.tag for op in task_operations(host, host.load_vehicle("zeno_ros")) if op.subtree]
    hull_tags = [op.tag for op in task_operations(host, host.load_vehicle("hull_inspector")) if op.subtree]
    tbm1 = _scripted_tags(ROOT / "plugins" / "rami_poc" / "scenarios" / "tbm1.yaml")
    inspection = _scripted_tags(EXAMPLES / "hull_inspector" / "sessions" / "inspection.yaml")
    return {
        # "pass through" before any gate buoy is known fails, as TBM-1 says; then the scripted tasks.
        "rami_poc": _run(host, "rami_poc", None, ["pass through", *tbm1])
        + _run(host, "rami_poc", None, rami_tags)
        # no pipeline: the retried search fails twice, and what needs the pipeline fails
        + _run(host, "rami_poc", RAMI_SCENARIOS / "no_pipeline.yaml", rami_tags),
        "zeno_ros": _run(host, "zeno_ros", None, zeno_tags)
        + _run(host, "zeno_ros", _zeno_without_red_buoy_and_gate(folder), ["cross gate", "make move red A"]),
        "hull_inspector": _run(host, "hull_inspector", None, ["photograph", *inspection, *hull_tags])
        # a battery for one transect: the second fails on its battery check
        + _run(host, "hull_inspector", HULL_SCENARIOS / "low_battery.yaml", ["dive to depth", *["transect hull"] * 2]),
    }


def test_btcpp_ticks_the_leaves_py_trees_ticked(host: PluginHost, checker: Path, tmp_path: Path) -> None:
    sessions = _sessions(host, tmp_path)
    for vehicle, runs in sessions.items():
        failures = [r.tag for r in runs if r.status == "FAILURE"]
        assert failures, f"{vehicle}: no failing task was replayed"
        assert sum(len(r.ticks) for r in runs) > len(runs), vehicle
        _, xml = export_to(host, vehicle, tmp_path)
        assert compare(runs, replay_on_btcpp(checker, xml, runs, tmp_path)) == [], vehicle


def test_the_oracle_sees_a_wrong_mapping(host: PluginHost, checker: Path, tmp_path: Path) -> None:
    # Zeno's trees are Fallback(Sequence(...), mission failed): swapped, the failure branch would run first.
    runs = _run(host, "zeno_ros", None, ["go to NW goal"])
    _, xml = export_to(host, "zeno_ros", tmp_path)
    text = re.sub(r"<(/?)Fallback\b", r"<\1Sequence", xml.read_text(encoding="utf-8"))
    xml.write_text(text, encoding="utf-8")
    problems = compare(runs, replay_on_btcpp(checker, xml, runs, tmp_path))
    assert problems and "'go to NW goal'" in problems[0]


# Every mapped construct on core leaves, in a spec of its own (the RAMI spec with these trees added).
CONSTRUCTS: dict[str, dict[str, object]] = {
    "all_of_two": {
        "type": "parallel",
        "children": [
            {"type": "behaviour", "behaviour": "core.succeed", "params": {"ticks": 2}},
            {"type": "behaviour", "behaviour": "core.wait", "params": {"ticks": 4}},
        ],
    },
    "one_of_two": {
        "type": "parallel",
        "policy": "success_on_one",
        "children": [
            {"type": "behaviour", "behaviour": "core.wait", "params": {"ticks": 5}},
            {"type": "behaviour", "behaviour": "core.succeed", "params": {"ticks": 2}},
        ],
    },
    "reactive": {
        "type": "sequence",
        "memory": False,
        "children": [
            {
                "type": "behaviour",
                "behaviour": "core.check_memory",
                "params": {"field": "target_acquired", "equals": False},
            },
            {"type": "behaviour", "behaviour": "core.wait", "params": {"ticks": 3}},
        ],
    },
    "reactive_fallback": {
        "type": "selector",
        "memory": False,
        "children": [
            {"type": "behaviour", "behaviour": "core.fail"},
            {"type": "behaviour", "behaviour": "core.wait", "params": {"ticks": 3}},
        ],
    },
    "decorated": {
        "type": "sequence",
        "children": [
            {"type": "inverter", "child": {"type": "behaviour", "behaviour": "core.fail"}},
            {
                "type": "failure_is_success",
                "child": {"type": "behaviour", "behaviour": "core.fail", "params": {"ticks": 2}},
            },
            {
                "type": "repeat",
                "attempts": 3,
                "child": {"type": "behaviour", "behaviour": "core.succeed", "params": {"ticks": 2}},
            },
            {"type": "one_shot", "child": {"type": "behaviour", "behaviour": "core.succeed", "params": {"ticks": 2}}},
            {
                "type": "timeout",
                "duration": 60,
                "child": {"type": "behaviour", "behaviour": "core.wait", "params": {"ticks": 3}},
            },
            {
                "type": "inverter",
                "child": {"type": "running_is_failure", "child": {"type": "behaviour", "behaviour": "core.wait"}},
            },
            {"type": "retry", "attempts": 3, "child": {"type": "behaviour", "behaviour": "core.fail"}},
        ],
    },
    "forced_failure": {"type": "success_is_failure", "child": {"type": "behaviour", "behaviour": "core.succeed"}},
}


def _construct_spec(folder: Path) -> Path:
    data = one_file_data(ROOT / "plugins" / "rami_poc" / "src" / "rami_poc" / "vehicle.yaml")
    data["behavior_trees"].update(CONSTRUCTS)
    data["operations"] += [{"tag": f"try {name}", "description": name, "subtree": name} for name in CONSTRUCTS]
    path = folder / "vehicle.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def test_every_mapped_construct_agrees_on_btcpp(host: PluginHost, checker: Path, tmp_path: Path) -> None:
    from mmframework.btcpp import export_btcpp

    spec = load_spec(_construct_spec(tmp_path))
    recorder = TraceRecorder(Executor(host.vehicle_for(spec), host.vehicle_for(spec).make_world(None, 0)))
    # "try decorated" twice: the second run finds its one_shot done and ends in the retried failure again.
    runs = [recorder.run_task(f"try {name}") for name in [*CONSTRUCTS, "decorated"]]
    assert [r.status for r in runs] == ["SUCCESS", "SUCCESS", "SUCCESS", "SUCCESS", "FAILURE", "FAILURE", "FAILURE"]
    xml = tmp_path / "constructs.xml"
    xml.write_text(export_btcpp(spec, host, spec.operations), encoding="utf-8")
    assert compare(runs, replay_on_btcpp(checker, xml, runs, tmp_path)) == []


def test_the_documented_parallel_difference(host: PluginHost, checker: Path, tmp_path: Path) -> None:
    # py_trees ticks every child of a parallel before deciding; BT.CPP stops at the first failure (docs/btcpp.md).
    data = yaml.safe_load(_construct_spec(tmp_path).read_text(encoding="utf-8"))
    data["behavior_trees"]["all_of_two"]["children"].insert(0, {"type": "behaviour", "behaviour": "core.fail"})
    (tmp_path / "vehicle.yaml").write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    spec = load_spec(tmp_path / "vehicle.yaml")
    from mmframework.btcpp import export_btcpp

    runs = [
        TraceRecorder(Executor(host.vehicle_for(spec), host.vehicle_for(spec).make_world(None, 0))).run_task(
            "try all_of_two"
        )
    ]
    xml = tmp_path / "constructs.xml"
    xml.write_text(export_btcpp(spec, host, spec.operations), encoding="utf-8")
    replayed = replay_on_btcpp(checker, xml, runs, tmp_path)
    assert [t.index for t in runs[0].ticks] == [0, 1, 2] and [t.index for t in replayed[0].ticks] == [0]
    assert runs[0].status == replayed[0].status == "FAILURE"


def test_the_checker_refuses_a_port_the_model_does_not_declare(host: PluginHost, checker: Path, tmp_path: Path) -> None:
    _, xml = export_to(host, "rami_poc", tmp_path)
    xml.write_text(
        xml.read_text(encoding="utf-8").replace('report="Gate crossed."', 'report="Gate crossed." speed="2"')
    )
    with pytest.raises(CheckerError, match=r"a port with name \[speed\] is found in the XML"):
        run_checker(checker, xml)
