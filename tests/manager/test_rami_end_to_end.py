"""A scripted RAMI session on a small, really trained planner: the whole stack, no stand-ins."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mmframework.cli import main
from mmframework.manager.session_log import read_session_log
from mmframework.plugins import make_host

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "plugins" / "rami_poc" / "scenarios" / "tbm1_faults.yaml"


@pytest.mark.slow
def test_tbm1_with_faults_on_a_small_trained_model(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], rami_cache: Path
) -> None:
    # The session's small model (tests/conftest.py); training it again is a no-op that must succeed.
    monkeypatch.setenv("MMF_CACHE_DIR", str(rami_cache))
    assert main(["train", "rami_poc", "--epochs", "1", "--examples-per-batch", "6"]) == 0
    capsys.readouterr()
    session = tmp_path / "session"
    code = main(["run", "rami_poc", "--script", str(SCRIPT), "--session-dir", str(session)])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert "SESSION REPORT: TBM-1 with faults" in out
    report = json.loads((session / "report.json").read_text())
    assert report["commands_sent"] == 7
    assert report["mean_confidence"] is not None
    declared = set(make_host().load_vehicle("rami_poc").tags)
    events = read_session_log(session / "session.jsonl")
    plans = [e for e in events if e["kind"] == "plan"]
    assert len(plans) >= 7
    # Constrained decoding on the real model: nothing undeclared is ever planned, let alone run.
    assert all(set(p["tags"]) <= declared for p in plans)
    assert {e["tag"] for e in events if e["kind"] == "task_start"} <= declared - {"skip"}
    state = json.loads((session / "state.json").read_text())
    assert state["pending"] == []
