"""`mmf serve --resume --script`: a queue left by the last run is finished with the script's operator.

A confirm-always task (RAMI's ``clear memory``) waiting in the saved queue asks its question before the script's
first step; the script's default answer must reach it, as it does under `mmf run --script --resume`.
"""

from __future__ import annotations

import os
import select
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import yaml

from mmframework.manager.session_log import read_session_log
from mmframework.manager.state import ManagerState, PendingTask
from mmframework.memory import MissionMemory
from mmframework.plugins import make_host

URL_LINE = "open this URL"


def _read_until_url(child: subprocess.Popen[str], timeout: float) -> str:
    """The child's stdout up to the console's URL line, or all of it when the child ends first."""
    assert child.stdout is not None
    seen = ""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        ready, _, _ = select.select([child.stdout], [], [], 0.5)
        if ready:
            line = child.stdout.readline()
            if not line:
                break  # the child closed its stdout: it ended
            seen += line
            if URL_LINE in line:
                return seen
        elif child.poll() is not None:
            break
    return seen


def test_serve_resume_asks_the_scripts_operator_for_a_confirm_task_left_in_the_queue(
    tmp_path: Path, model_cache: Callable[[str], Path]
) -> None:
    spec = make_host().load_vehicle("rami_poc")
    session = tmp_path / "session"
    session.mkdir()
    pending = [PendingTask("clear memory", "clear the memory")]
    ManagerState(memory=MissionMemory.defaults(spec).as_dict(), pending=pending).save(session / "state.json")
    script = tmp_path / "script.yaml"
    steps = [{"command": "emerge to the surface"}]
    script.write_text(yaml.safe_dump({"name": "resume", "default_answer": "no", "steps": steps}), encoding="utf-8")
    env = os.environ | {"MMF_CACHE_DIR": str(model_cache("rami_poc"))}
    command = [sys.executable, "-m", "mmframework", "serve", "rami_poc", "--script", str(script)]
    command += ["--session-dir", str(session), "--resume", "--port", "0", "--seed", "0"]
    child = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        out = _read_until_url(child, timeout=300)
    finally:
        if child.poll() is None:
            child.send_signal(signal.SIGINT)
        _, err = child.communicate(timeout=60)
    assert URL_LINE in out, f"mmf serve did not start its console:\n{out}\n{err}"
    confirms = [e for e in read_session_log(session / "session.jsonl") if e["kind"] == "confirm"]
    assert [(c["tag"], c["answer"], c["run"]) for c in confirms] == [("clear memory", "no", False)]
    assert ManagerState.load(session / "state.json").pending == []
