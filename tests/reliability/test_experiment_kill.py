"""`mmf experiment`: a second run into one report folder is refused while the first holds it; after kill -9
the last complete report is still there, no session log of the killed run is, and a rerun gives the same report.

The planner is a torch-free lookup model of the Zeno dataset, so a run takes seconds, not a training.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from .conftest import assert_one_error_line, kill_child, run_cli, start_paused

PLUGIN = """
import os, time
from pathlib import Path

import mmframework
from mmframework.testing.lookup import LookupBackend


@mmframework.hookimpl
def mmf_register_model_backends(register):
    register("lookup", LookupBackend)


@mmframework.hookimpl
def mmf_observe_manager_event(event):
    marker = os.environ.get("MMF_TEST_PAUSE")
    if marker and event.kind == "task_result":
        Path(marker).touch()
        time.sleep(120)
"""


def _lookup_model(folder: Path, plugins: Path) -> Path:
    from mmframework.dataset import build_dataset
    from mmframework.plugins import make_host
    from mmframework.testing.lookup import LookupBackend
    from mmframework.training import spec_hash, to_train_examples, train_settings

    host = make_host(plugins)
    spec = host.load_vehicle("zeno_ros")
    data = build_dataset(host.vehicle_for(spec))
    model = folder / "zeno-lookup"
    LookupBackend().train(to_train_examples(data.train, spec), [], train_settings(host.vehicle_for(spec)), model)
    meta = {"vehicle": "zeno_ros", "backend": "lookup", "spec_hash": spec_hash(spec), "overrides": {}}
    (model / "metadata.json").write_text(json.dumps(meta))
    return model


def _outcome(out: Path) -> dict[str, Any]:
    """The report without its timings and resource figures."""
    report = json.loads((out / "zeno_ros-experiment.json").read_text())
    sessions = [{k: s[k] for k in ("session", "manager", "steps", "commands_sent")} for s in report["sessions"]]
    return {"success": report["success_overall"], "sessions": sessions, "test": report["test_accuracy"]}


def test_killed_experiment_keeps_the_last_report_and_reruns_to_the_same_one(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    plugins = tmp_path / "plugins"
    plugins.mkdir()
    (plugins / "lookup_plugin.py").write_text(PLUGIN, encoding="utf-8")
    env = {"MMF_CACHE_DIR": str(tmp_path / "cache"), "MMF_PLUGINS_DIR": str(plugins)}
    for key, value in env.items():
        monkeypatch.setenv(key, value)
    monkeypatch.delenv("MMF_TEST_PAUSE", raising=False)
    monkeypatch.chdir(tmp_path)
    model = _lookup_model(tmp_path, plugins)
    args = ["experiment", "zeno_ros", "--adapter", str(model), "--sessions", "1", "--out", "out"]
    assert run_cli(capsys, *args).code == 0
    first = _outcome(tmp_path / "out")
    logs_before = sorted(str(p.relative_to(tmp_path)) for p in (tmp_path / "out").rglob("*.jsonl"))

    child = start_paused(args, env, tmp_path / "paused")
    try:
        assert_one_error_line(run_cli(capsys, *args), contains=f"is in use by PID {child.pid}")
    finally:
        kill_child(child)
    # The killed run wrote into a hidden staging folder only: the visible report and logs are the first run's.
    assert _outcome(tmp_path / "out") == first
    assert sorted(str(p.relative_to(tmp_path)) for p in (tmp_path / "out").rglob("*.jsonl") if "/." not in str(p)) == (
        logs_before
    )

    assert run_cli(capsys, *args).code == 0
    assert _outcome(tmp_path / "out") == first
