"""The third vehicle end to end, as the porting guide runs it: dataset, a small real model, evaluation, a scripted
session, and suggested examples from both the report and the session log (a few minutes on 2 cores)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from mmframework.cli import main

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
SCRIPT = EXAMPLES / "hull_inspector" / "sessions" / "inspection.yaml"


@pytest.mark.slow
def test_hull_inspector_from_dataset_to_session(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    pytest.importorskip("torch")
    monkeypatch.setenv("MMF_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.chdir(tmp_path)

    def mmf(*args: str) -> str:
        code = main(["--plugins-dir", str(EXAMPLES), *args])
        out, err = capsys.readouterr()
        assert code == 0, f"mmf {' '.join(args)} failed: {err}"
        return out

    assert "13 dataset plans" in mmf("validate", "hull_inspector")
    mmf("build-dataset", "hull_inspector", "--out", "datasets/hull_inspector")
    stats = json.loads((tmp_path / "datasets" / "hull_inspector" / "stats.json").read_text())
    assert stats["vehicle"] == "hull_inspector"

    out = mmf("train", "hull_inspector", "--epochs", "1", "--examples-per-batch", "4")
    assert "Epoch (Step)" in out
    assert "up to date" in mmf("train", "hull_inspector", "--epochs", "1", "--examples-per-batch", "4")

    mmf("evaluate", "hull_inspector", "--no-confidence", "--out", "reports/hull_inspector")
    report = json.loads((tmp_path / "reports" / "hull_inspector" / "report.json").read_text())
    assert report["vehicle"] == "hull_inspector" and report["count"] == 12

    assert "threshold" in mmf("calibrate", "hull_inspector", "--target-error", "0.01")
    mmf("evaluate", "hull_inspector", "--decision", "fitted", "--out", "reports/hull_inspector-fitted")
    fitted = json.loads((tmp_path / "reports" / "hull_inspector-fitted" / "report.json").read_text())
    assert fitted["decisions"]["policy"]["scheme"] == "fitted"
    assert all(r["decision"] in {"execute", "clarify", "skip"} for r in fitted["results"])

    out = mmf("run", "hull_inspector", "--script", str(SCRIPT), "--session-dir", "sessions/hull_inspector")
    assert "SESSION REPORT: hull inspection" in out
    session = json.loads((tmp_path / "sessions" / "hull_inspector" / "report.json").read_text())
    assert session["commands_sent"] == 4
    events = (tmp_path / "sessions" / "hull_inspector" / "session.jsonl").read_text().splitlines()
    assert sum(json.loads(e)["kind"] == "command" for e in events) == 4

    mmf("suggest-examples", "hull_inspector", "--from-report", "reports/hull_inspector", "--out", "from-report.yaml")
    mmf("suggest-examples", "hull_inspector", "--from-session", "sessions/hull_inspector", "--out", "from-session.yaml")
    for name in ("from-report.yaml", "from-session.yaml"):
        assert "dataset" in yaml.safe_load((tmp_path / name).read_text())
