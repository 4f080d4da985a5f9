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

from mmframework.manager.planning import ModelPlanner
from mmframework.manager.session import open_manager
from mmframework.manager.session_log import read_session_log
from mmframework.plugins import make_host

CHILD = """
import sys, time
sys.path.insert(0, {tests!r})
import mmframework
from pathlib import Path
from rule_model import Rule, RuleModel
from mmframework.manager.planning import ModelPlanner
from mmframework.manager.session import open_manager
from mmframework.plugins import make_host

class SlowObserver:
    # Slows the session down after each task so the parent can kill it between tasks.
    @mmframework.hookimpl
    def observe_manager_event(self, event):
        if event.kind == "task_result":
            time.sleep(0.4)

host = make_host()
host.pm.register(SlowObserver(), name="slow")
spec = host.load_vehicle("rami_poc")
model = RuleModel([Rule("gate", "find yellow buoy, find yellow buoy, pass through")])
manager = open_manager(host, "rami_poc", session_dir=Path({session!r}), planner=ModelPlanner(spec, host, model))
manager.handle("cross the gate")
"""


def test_sigkill_then_resume_keeps_completed_tasks_and_queue(tmp_path: Path) -> None:
    session = tmp_path / "session"
    code = CHILD.format(tests=str(Path(__file__).parent), session=str(session))
    child = subprocess.Popen([sys.executable, "-c", code])
    state_file = session / "state.json"
    deadline = time.monotonic() + 60
    state: dict[str, list[object]] = {}
    while time.monotonic() < deadline:
        if state_file.exists():
            state = json.loads(state_file.read_text())
            if state["completed"]:
                break
        time.sleep(0.02)
    os.kill(child.pid, signal.SIGKILL)
    child.wait()
    assert state.get("completed") == ["find yellow buoy"], state

    host = make_host()
    spec = host.load_vehicle("rami_poc")
    with open_manager(
        host, "rami_poc", session_dir=session, resume=True, planner=ModelPlanner(spec, host, RuleModel([]))
    ) as manager:
        assert manager.completed == ["find yellow buoy"]
        assert manager.memory["yellow_buoys"] == 1
        assert [p.tag for p in manager.pending] == ["find yellow buoy", "pass through"]
        manager.run_pending()
        assert manager.completed == ["find yellow buoy", "find yellow buoy", "pass through"]
    results = [e for e in read_session_log(session / "session.jsonl") if e["kind"] == "task_result"]
    # The log keeps the task finished before the kill, then the two run after the resume.
    assert [r["tag"] for r in results] == ["find yellow buoy", "find yellow buoy", "pass through"]
