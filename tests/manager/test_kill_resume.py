"""Kill the manager process mid-queue (SIGKILL), start again with resume: nothing completed is lost."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from rule_model import RuleModel

from mmframework.manager.session import open_manager
from mmframework.manager.session_log import read_session_log
from mmframework.planning import ModelPlanner
from mmframework.plugins import make_host

CHILD = """
import sys, time
sys.path.insert(0, {tests!r})
import mmframework
from pathlib import Path
from rule_model import Rule, RuleModel
from mmframework.planning import ModelPlanner
from mmframework.manager.session import open_manager
from mmframework.plugins import make_host

class HoldAfterFirstTask:
    # Signals the parent after the first task's result, then waits to be killed: a deterministic kill point.
    @mmframework.hookimpl
    def mmf_observe_manager_event(self, event):
        if event.kind == "task_result":
            Path({session!r}, "first-task-done").touch()
            time.sleep(120)

host = make_host()
host.pm.register(HoldAfterFirstTask(), name="hold")
vehicle = host.vehicle("rami_poc")
model = RuleModel([Rule("gate", "find yellow buoy, find yellow buoy, pass through")])
manager = open_manager(host, "rami_poc", session_dir=Path({session!r}), planner=ModelPlanner(vehicle, model))
manager.handle("cross the gate")
"""


def test_sigkill_then_resume_keeps_completed_tasks_and_queue(tmp_path: Path) -> None:
    session = tmp_path / "session"
    code = CHILD.format(tests=str(Path(__file__).parent), session=str(session))
    child = subprocess.Popen([sys.executable, "-c", code])
    marker = session / "first-task-done"
    deadline = time.monotonic() + 120
    while not marker.exists() and time.monotonic() < deadline and child.poll() is None:
        time.sleep(0.02)
    os.kill(child.pid, signal.SIGKILL)
    child.wait()
    state = json.loads((session / "state.json").read_text())
    assert state.get("completed") == ["find yellow buoy"], state

    host = make_host()
    spec = host.load_vehicle("rami_poc")
    with open_manager(
        host, "rami_poc", session_dir=session, resume=True, planner=ModelPlanner(host.vehicle_for(spec), RuleModel([]))
    ) as manager:
        assert manager.completed == ["find yellow buoy"]
        assert manager.memory["yellow_buoys"] == 1
        assert [p.tag for p in manager.pending] == ["find yellow buoy", "pass through"]
        manager.run_pending()
        assert manager.completed == ["find yellow buoy", "find yellow buoy", "pass through"]
    results = [e for e in read_session_log(session / "session.jsonl") if e["kind"] == "task_result"]
    # The log keeps the task finished before the kill, then the two run after the resume.
    assert [r["tag"] for r in results] == ["find yellow buoy", "find yellow buoy", "pass through"]
