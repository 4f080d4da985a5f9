"""The scripted operators' files: set 1 uses training variations, sets 2 and 3 test variations, each command
once; sets 1 and 2 follow the RAMI order, set 3 a different order per session; every tag is a mission."""

from __future__ import annotations

from pathlib import Path

import pytest
from zeno_ros.experiment.errors import ExperimentError, SessionsError
from zeno_ros.experiment.sessions import (
    RAMI_ORDER,
    SETS,
    experiment_sessions,
    load_operator,
    load_operators,
    load_tasks,
    sessions_dir,
)
from zeno_ros.missions import MissionsFile

from mmframework.spec.models import VehicleSpec


def variations(spec: VehicleSpec, plan: tuple[str, ...], split: str) -> set[str]:
    """Every command variation of ``split`` whose request's classic plan is ``plan``."""
    requests = {p.request for p in spec.dataset.plans if p.prompt_type == "classic" and tuple(p.plan) == plan}
    return {v for r in requests for v in getattr(spec.dataset.requests[r], split)}


def test_set_1_uses_training_and_sets_2_3_test_variations(spec: VehicleSpec) -> None:
    for op in load_operators():
        for set_name in SETS:
            split = "train" if set_name == "set1_training" else "test"
            for step in op.sessions[set_name]:
                assert step.command in variations(spec, step.task.expect, split), (op.name, set_name, step.command)


def test_each_command_is_used_once_and_set_3_differs_from_set_2() -> None:
    operators = load_operators()
    for set_name in SETS:
        commands = [s.command for op in operators for s in op.sessions[set_name]]
        assert len(commands) == len(set(commands)), set_name
    set2 = {s.command for op in operators for s in op.sessions["set2_test"]}
    assert not set2 & {s.command for op in operators for s in op.sessions["set3_order"]}


def test_sets_1_and_2_follow_the_rami_order_and_set_3_varies_it() -> None:
    operators = load_operators()
    for op in operators:
        for set_name in ("set1_training", "set2_test"):
            assert tuple(s.task.id for s in op.sessions[set_name]) == RAMI_ORDER
    orders = [tuple(s.task.id for s in op.sessions["set3_order"]) for op in operators]
    assert len(set(orders)) == len(orders)
    assert all(order[:4] != RAMI_ORDER for order in orders)


def test_every_tag_is_a_mission_of_the_missions_file(spec: VehicleSpec) -> None:
    config = MissionsFile().reload()
    known = {*config.tags, spec.manager.skip_tag}
    tasks = load_tasks()
    for task in tasks.tasks.values():
        assert set(task.expect) <= known
        assert all(set(c) <= known for c in task.rule_based)
    for failed, plan_b in tasks.plan_b.items():
        assert failed in config.missions and set(plan_b) <= known


def test_experiment_sessions_takes_one_operator_per_session() -> None:
    sessions = experiment_sessions(load_operators(), 2)
    assert [s.name for s in sessions[:2]] == ["set1_training/operator_1", "set1_training/operator_2"]
    assert len(sessions) == 6
    with pytest.raises(ExperimentError, match="between 1 and 5"):
        experiment_sessions(load_operators(), 6)


def test_an_unknown_task_is_named_with_file_and_field(tmp_path: Path) -> None:
    text = (sessions_dir() / "operator_1.yaml").read_text(encoding="utf-8").replace("task: cross_gate", "task: gate", 1)
    path = tmp_path / "operator_1.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(SessionsError, match=r"operator_1\.yaml.*sessions\.set1_training\.1\.task: unknown task 'gate'"):
        load_operator(path, load_tasks())


def test_an_operator_without_a_set_is_refused(tmp_path: Path) -> None:
    text = (sessions_dir() / "operator_1.yaml").read_text(encoding="utf-8")
    path = tmp_path / "operator_9.yaml"
    path.write_text(text.split("  set3_order:")[0], encoding="utf-8")
    with pytest.raises(SessionsError, match="no session for set3_order"):
        load_operator(path, load_tasks())


def test_a_folder_without_operators_is_refused(tmp_path: Path) -> None:
    with pytest.raises(SessionsError, match="no operator_"):
        load_operators(tmp_path, load_tasks())
