"""Two processes on one state: the second is told "in use by PID N"; after kill -9 the rerun or resume completes.

A child `mmf` process pauses at a deterministic point (a plugin hook touches a marker file and sleeps), the
test acts while it holds its lock, then SIGKILLs it: the kernel drops the flock with the process.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest

from .conftest import assert_one_error_line, kill_child, run_cli, start_paused

TOY_SPEC = Path(__file__).resolve().parents[1] / "confidence" / "toy_vehicle.yaml"
TESTS = Path(__file__).resolve().parents[1]

# The lookup backend of the toy vehicle, pausing before it saves when MMF_TEST_PAUSE names a marker file.
TRAIN_PLUGIN = f"""
import os, time
from pathlib import Path

import mmframework
from mmframework.testing.lookup import LookupBackend


class PausingLookup(LookupBackend):
    def train(self, train, val, settings, out_dir, progress=None, resume=False):
        marker = os.environ.get("MMF_TEST_PAUSE")
        if marker:
            Path(marker).touch()
            time.sleep(120)
        return super().train(train, val, settings, out_dir, progress=progress, resume=resume)


@mmframework.hookimpl
def mmf_register_vehicles(register):
    register("toy_gate", Path({str(TOY_SPEC)!r}))


@mmframework.hookimpl
def mmf_register_model_backends(register):
    register("lookup", PausingLookup)
"""


@pytest.fixture
def toy_env(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> dict[str, str]:
    plugins = tmp_path / "plugins"
    plugins.mkdir()
    (plugins / "toy_plugin.py").write_text(TRAIN_PLUGIN, encoding="utf-8")
    env = {"MMF_CACHE_DIR": str(tmp_path / "cache"), "MMF_PLUGINS_DIR": str(plugins)}
    for key, value in env.items():
        monkeypatch.setenv(key, value)
    monkeypatch.delenv("MMF_TEST_PAUSE", raising=False)
    monkeypatch.chdir(tmp_path)
    return env


def _model_files(cache: Path) -> dict[str, bytes]:
    """The trained model's files (metadata without its timings), for comparing two runs."""
    (folder,) = [p for p in cache.iterdir() if not p.name.startswith(".")]
    files = {p.name: p.read_bytes() for p in folder.iterdir() if p.name not in ("metadata.json",)}
    meta = json.loads((folder / "metadata.json").read_text())
    files["metadata"] = json.dumps({k: meta[k] for k in ("dataset_hash", "spec_hash", "examples", "history")}).encode()
    return files


def test_second_train_is_refused_and_a_killed_train_reruns_to_the_same_model(
    toy_env: dict[str, str], tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    args = ["train", "toy_gate", "--epochs", "1", "--examples-per-batch", "6"]
    child = start_paused(args, toy_env, tmp_path / "paused")
    try:
        second = run_cli(capsys, *args)
        assert_one_error_line(second, contains=f"is in use by PID {child.pid}")
        assert "model folder" in second.err
    finally:
        kill_child(child)
    cache = tmp_path / "cache"
    assert not list(cache.glob("*/metadata.json"))  # killed before the model was complete: none claims to be
    assert run_cli(capsys, *args).code == 0
    assert not list(cache.glob("*.partial"))
    killed_then_rerun = _model_files(cache)

    monkeypatch.setenv("MMF_CACHE_DIR", str(tmp_path / "fresh"))
    assert run_cli(capsys, *args).code == 0
    assert _model_files(tmp_path / "fresh") == killed_then_rerun


SESSION_CHILD = """
import sys, time
sys.path.insert(0, {tests!r})
import mmframework
from pathlib import Path
from rule_model import Rule, RuleModel
from mmframework.planning import ModelPlanner
from mmframework.manager.session import open_manager
from mmframework.plugins import make_host

class HoldAfterFirstTask:
    @mmframework.hookimpl
    def mmf_observe_manager_event(self, event):
        if event.kind == "task_result":
            Path({marker!r}).touch()
            time.sleep(120)

host = make_host()
host.pm.register(HoldAfterFirstTask(), name="hold")
vehicle = host.vehicle("rami_poc")
model = RuleModel([Rule("gate", "find yellow buoy, find yellow buoy, pass through")])
manager = open_manager(host, "rami_poc", session_dir=Path({session!r}), planner=ModelPlanner(vehicle, model))
manager.handle("cross the gate")
"""


def test_second_run_resume_on_a_held_session_is_refused_until_the_holder_dies(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    session = tmp_path / "session"
    marker = tmp_path / "held"
    code = SESSION_CHILD.format(tests=str(TESTS / "manager"), marker=str(marker), session=str(session))
    child = subprocess.Popen([sys.executable, "-c", code], stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while not marker.exists() and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    assert marker.exists(), child.stderr.read().decode()[-2000:] if child.stderr else ""
    state_before = (session / "state.json").read_bytes()
    try:
        for extra in ([], ["--resume"]):
            result = run_cli(capsys, "run", "rami_poc", "--session-dir", str(session), *extra)
            assert_one_error_line(result, contains=f"session {session} is in use by PID {child.pid}")
        assert (session / "state.json").read_bytes() == state_before
    finally:
        kill_child(child)

    monkeypatch.syspath_prepend(str(TESTS / "manager"))
    from rule_model import RuleModel

    from mmframework.manager.session import open_manager
    from mmframework.planning import ModelPlanner
    from mmframework.plugins import make_host

    host = make_host()
    spec = host.load_vehicle("rami_poc")
    planner = ModelPlanner(host.vehicle_for(spec), RuleModel([]))
    with open_manager(host, "rami_poc", session_dir=session, resume=True, planner=planner) as manager:
        assert manager.completed == ["find yellow buoy"]
        manager.run_pending()
        assert manager.completed == ["find yellow buoy", "find yellow buoy", "pass through"]
    # Closed: the next session opens at once.
    with open_manager(host, "rami_poc", session_dir=session, resume=True, planner=planner) as again:
        assert again.completed == ["find yellow buoy", "find yellow buoy", "pass through"]
