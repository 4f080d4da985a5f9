"""The experiment harness: both managers over the real simulator with a planner that answers from the
dataset (fast, no torch), the report files, the resource sampler; and `mmf experiment --quick` end to end."""

from __future__ import annotations

import json
import re
import time
from collections.abc import Sequence
from pathlib import Path

import pytest
from zeno_ros.experiment.harness import SESSIONS_FOLDER, run_sessions
from zeno_ros.experiment.report import ExperimentInputs, build_report, describe, write_report
from zeno_ros.experiment.resources import ResourceSampler, rss_mb
from zeno_ros.experiment.sessions import experiment_sessions, load_operators, load_tasks

from mmframework.cli import main
from mmframework.fileio import replace_folder_atomic
from mmframework.planner.backend import OneOf, OutputConstraint
from mmframework.plugins import PluginHost
from mmframework.spec.models import VehicleSpec


class DatasetModel:
    """Plans a command as its request group's classic plan, and plan A's failure as plan B."""

    def __init__(self, spec: VehicleSpec) -> None:
        self.plan_of: dict[str, str] = {}
        for plan in spec.dataset.plans:
            if plan.prompt_type == "classic":
                group = spec.dataset.requests[plan.request]
                for command in (*group.train, *group.test):
                    self.plan_of.setdefault(command.lower(), ", ".join(plan.plan))

    def generate(
        self,
        prompts: Sequence[str],
        *,
        constraint: OutputConstraint | None,
        temperature: float = 0.0,
        seed: int | None = None,
    ) -> list[str]:
        out = []
        for prompt in prompts:
            if isinstance(constraint, OneOf) or "Answer only with:" in prompt:
                out.append("1.0")
            elif "Failure context: Mission 'make move" in prompt:
                out.append("make move B")
            elif "Failure context: Mission 'map buoy area A'" in prompt:
                out.append("map buoy area B")
            else:
                match = re.search(r"^Command: (.*)$", prompt, flags=re.MULTILINE)
                out.append(self.plan_of.get(match.group(1).lower() if match else "", "skip"))
        return out

    def save(self, directory: Path) -> None:
        directory.mkdir(parents=True, exist_ok=True)


def test_both_managers_serve_every_task_and_the_report_is_written(
    plugin_host: PluginHost, spec: VehicleSpec, tmp_path: Path
) -> None:
    tasks = load_tasks()
    sessions = experiment_sessions(load_operators(tasks=tasks), 1)
    lines: list[str] = []
    results = run_sessions(plugin_host, spec, DatasetModel(spec), sessions, tasks, tmp_path / "logs", lines.append)
    assert len(results) == 6 and len(lines) == 3
    by = {(r.session, r.manager): r for r in results}
    slm = by[("set3_order/operator_1", "slm")]
    # Moves before the map: make move A fails, plan B finds and circles every buoy; the map then succeeds.
    moves = next(s for s in slm.steps if s.task == "buoy_moves")
    assert moves.missions[0] == "make move black A:FAILURE" and moves.success
    assert [s.status for s in slm.steps if s.task in {"pipeline", "stop"}] == ["skipped", "stopped"]
    rule = by[("set3_order/operator_1", "rule_based")]
    assert next(s for s in rule.steps if s.task == "pipeline").commands == 4
    assert (tmp_path / "logs" / "set1_training" / "operator_1" / "rule_based.txt").read_text().startswith("$ mmf send")
    assert slm.latencies_ms and all(x >= 0 for x in slm.latencies_ms)

    report = build_report(results, ExperimentInputs({"folder": "dataset model"}, None, 1.0, True, 1))
    assert report["success_overall"]["slm"] == {"served": 13, "tasks": 13, "rate": 1.0}
    assert report["success_overall"]["rule_based"]["rate"] == 1.0
    # The rule-based operator sends plan B by hand: 4 tasks, 5 commands in the RAMI order.
    assert by[("set1_training/operator_1", "rule_based")].commands_sent == 5
    assert report["effort"]["rule_based"]["missions_per_session"]["max"] == 11
    assert report["targets"]["slm_success>=rule_based"] is True
    md, js, png = write_report(report, tmp_path / "out")
    text = md.read_text(encoding="utf-8")
    assert "## Success rates" in text and "Confidence score by mission type: sets 1-3" in text
    assert json.loads(js.read_text(encoding="utf-8"))["vehicle"] == "zeno_ros"
    assert png.stat().st_size > 10_000


def test_a_wrong_plan_is_blamed_on_the_slm_only(plugin_host: PluginHost, spec: VehicleSpec, tmp_path: Path) -> None:
    tasks = load_tasks()
    session = experiment_sessions(load_operators(tasks=tasks), 1)[0]
    model = DatasetModel(spec)
    model.plan_of = {k: ("map buoy area A" if v == "make move A" else v) for k, v in model.plan_of.items()}
    (slm, rule) = run_sessions(plugin_host, spec, model, [session], tasks, tmp_path, lambda _: None)
    moves = next(s for s in slm.steps if s.task == "buoy_moves")
    assert not moves.success and moves.blame == "slm"
    assert all(s.success for s in rule.steps)


def test_describe_and_the_resource_sampler() -> None:
    assert describe([]) == {"n": 0, "mean": None, "std": None, "min": None, "max": None}
    assert describe([1.0, 3.0]) == {"n": 2, "mean": 2.0, "std": 1.414, "min": 1.0, "max": 3.0}
    with ResourceSampler(interval=0.01) as sampler:
        deadline = time.perf_counter() + 0.1
        while time.perf_counter() < deadline:
            pass
    usage = sampler.usage
    assert usage is not None and usage.samples >= 3
    assert 0 < usage.rss_mean <= usage.rss_peak and usage.cpu_peak > 0
    assert rss_mb() > 0
    with pytest.raises(ValueError, match="interval must be positive"):
        ResourceSampler(interval=0)


def test_a_run_s_session_logs_replace_the_last_run_s_only_when_it_finishes(tmp_path: Path) -> None:
    logs = tmp_path / SESSIONS_FOLDER
    with replace_folder_atomic(logs) as first:  # the first run: no old logs to remove
        (first / "set1_training").mkdir(parents=True)
        (first / "set1_training" / "session-1797200000.jsonl").write_text("old\n", encoding="utf-8")
    assert [p.name for p in (logs / "set1_training").iterdir()] == ["session-1797200000.jsonl"]
    with pytest.raises(RuntimeError, match="session broke"), replace_folder_atomic(logs) as failed:
        (failed / "set1_training").mkdir(parents=True)
        raise RuntimeError("session broke")
    assert not failed.exists() and [p.name for p in (logs / "set1_training").iterdir()] == ["session-1797200000.jsonl"]
    with replace_folder_atomic(logs) as second:
        (second / "set1_training").mkdir(parents=True)
        (second / "set1_training" / "session.jsonl").write_text("new\n", encoding="utf-8")
    assert not second.exists()
    assert [p.name for p in (logs / "set1_training").iterdir()] == ["session.jsonl"]


def test_unknown_vehicle_and_vehicle_without_harness(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    assert main(["experiment", "no_such_vehicle", "--out", str(tmp_path)]) == 1
    assert "no_such_vehicle" in capsys.readouterr().err
    assert main(["experiment", "rami_poc", "--out", str(tmp_path)]) == 1
    assert "has no experiment harness" in capsys.readouterr().err


def test_adapter_option_errors(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = ["--out", str(tmp_path / "out")]
    assert main(["experiment", "zeno_ros", "--quick", "--adapter", str(tmp_path), *out]) == 1
    assert "leave out --adapter or --quick" in capsys.readouterr().err
    missing = tmp_path / "no_model"
    assert main(["experiment", "zeno_ros", "--adapter", str(missing), *out]) == 1
    err = capsys.readouterr().err
    assert str(missing) in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()  # nothing written


@pytest.mark.slow
def test_mmf_experiment_quick_end_to_end(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Trains the small quick model into a fresh cache (minutes on 2 cores) and runs one session per set."""
    monkeypatch.setenv("MMF_CACHE_DIR", str(tmp_path / "cache"))
    stale = tmp_path / "out" / SESSIONS_FOLDER / "set1_training" / "operator_9"
    stale.mkdir(parents=True)
    assert main(["experiment", "zeno_ros", "--quick", "--out", str(tmp_path / "out")]) == 0
    logs = tmp_path / "out" / SESSIONS_FOLDER
    assert not stale.exists() and not list((tmp_path / "out").glob(".*"))  # no temp folder left
    assert sorted(p.name for p in logs.iterdir()) == ["set1_training", "set2_test", "set3_order"]
    assert all(p.name == "session.jsonl" for p in logs.glob("*/*/slm/session*.jsonl"))
    report = json.loads((tmp_path / "out" / "zeno_ros-experiment.json").read_text(encoding="utf-8"))
    assert report["quick"] is True and report["sessions_per_set"] == 1
    assert {s["set"] for s in report["sessions"]} == {"set1_training", "set2_test", "set3_order"}
    assert report["test_accuracy"]["examples"] > 0
    # zeno_ros refits on training + validation: the quick run trains once and keeps its last epoch.
    refit = report["model"]["refit"]
    assert 1 <= refit["kept_epoch"] <= 2 and refit["validation_examples"] > 0
    markdown = (tmp_path / "out" / "zeno_ros-experiment.md").read_text(encoding="utf-8")
    assert f"refit on training + validation, {refit['kept_epoch']} epochs" in markdown
    # Peak RSS is measured and reported (target < 800 MB, docs/benchmarks.md), not asserted: a test checks behaviour.
    assert report["resources"]["slm"]["rss_peak"]["max"] > 0
    assert "report written to" in capsys.readouterr().out

    # --adapter runs that model, from an empty cache, without training another.
    model = Path(report["model"]["folder"])
    monkeypatch.setenv("MMF_CACHE_DIR", str(tmp_path / "empty_cache"))
    args = ["experiment", "zeno_ros", "--adapter", str(model), "--sessions", "1", "--out", str(tmp_path / "again")]
    assert main(args) == 0
    again = json.loads((tmp_path / "again" / "zeno_ros-experiment.json").read_text(encoding="utf-8"))
    assert again["model"]["folder"] == str(model) and again["model"]["trained_now"] is False
    assert again["model"]["overrides"] == report["model"]["overrides"] != {}
    assert again["test_accuracy"] == report["test_accuracy"]  # the test split of the model's own dataset
    assert not (tmp_path / "empty_cache").exists() or not any((tmp_path / "empty_cache").iterdir())
