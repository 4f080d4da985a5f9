"""`mmf plan --json` and a `mmf run` session plan a command alike: same plan, scores, similarity and decision.

Both go through one planner (``ModelPlanner``) over one model bundle (``load_trained``); this holds them to it on
both bundled vehicles' trained models, with the same command, the same (default) memory and the same seed.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

import pytest
import yaml

from mmframework.cli import main
from mmframework.manager.session_log import read_session_log

CASES = [
    ("rami_poc", "find  the pipeline and follow it"),  # the doubled space: both collapse whitespace
    ("zeno_ros", "go to the goal and then cross the gate"),
]


@pytest.mark.parametrize(("vehicle", "command"), CASES)
def test_plan_json_and_a_run_session_agree(
    vehicle: str,
    command: str,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
    model_cache: Callable[[str], Path],
) -> None:
    monkeypatch.setenv("MMF_CACHE_DIR", str(model_cache(vehicle)))
    monkeypatch.chdir(tmp_path)
    assert main(["plan", vehicle, command, "--confidence", "--json", "--verbose", "--seed", "3"]) == 0
    planned = json.loads(capsys.readouterr().out)

    script = tmp_path / "script.yaml"
    steps = [{"command": command}]
    script.write_text(yaml.safe_dump({"name": "agree", "default_answer": "no", "steps": steps}), encoding="utf-8")
    session = tmp_path / "session"
    args = ["run", vehicle, "--script", str(script), "--session-dir", str(session), "--seed", "3"]
    assert main([*args, "--report", str(tmp_path / "report.json")]) == 0
    capsys.readouterr()
    first = next(e for e in read_session_log(session / "session.jsonl") if e["kind"] == "plan")

    assert planned["prompt"] == first["prompt"]  # the same memory and command reached the model
    assert (planned["plan"], planned["tags"]) == (first["text"], first["tags"])
    assert (planned["oc"], planned["src"], planned["cs"]) == (first["oc"], first["src"], first["cs"])
    assert planned["similarity"] == pytest.approx(first["similarity"])
    decision = first["decision"]
    assert planned["decision"] == decision["action"]
    assert planned["reasons"] == decision["reasons"]
    assert (planned["decision_score"], planned["decision_threshold"], planned["decision_scheme"]) == (
        decision["score"],
        decision["threshold"],
        decision["scheme"],
    )
