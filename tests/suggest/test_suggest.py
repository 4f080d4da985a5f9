"""`mmf suggest-examples`: observations from reports and session logs, and YAML that merges into a valid spec."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
import yaml

from mmframework.cli import main
from mmframework.errors import MmfError
from mmframework.plugins import make_host
from mmframework.spec.models import VehicleSpec
from mmframework.suggest import (
    Observation,
    SuggestError,
    observations_from_report,
    observations_from_session,
    read_report,
    render_suggestions,
    suggest_examples,
)

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
SPEC_FILE = EXAMPLES / "hull_inspector" / "src" / "hull_inspector" / "vehicle.yaml"


@pytest.fixture(scope="module")
def spec() -> VehicleSpec:
    return make_host(EXAMPLES, entry_points=False).load_vehicle("hull_inspector")


def result(command: str, target: str, predicted: str, cs: float | None, batch: str = "x") -> dict[str, Any]:
    return {"batch_id": batch, "command": command, "target": target, "predicted": predicted, "cs": cs}


REPORT: dict[str, Any] = {
    "vehicle": "hull_inspector",
    "results": [
        result(
            "go and examine whatever anomaly there is on the hull",
            "transect hull, inspect anomaly",
            "inspect anomaly",
            70.0,
        ),
        result("look at the defect please", "transect hull, inspect anomaly", "inspect anomaly", 65.0),
        result("take a photo", "photograph", "photograph", 30.0),
        result("abort", "abort", "abort", 95.0),
    ],
}


def merged(spec_file: Path, suggestion_text: str) -> VehicleSpec:
    """The spec with the suggestions applied as the file's header says: replace entries by id, append wordings."""
    data = yaml.safe_load(spec_file.read_text(encoding="utf-8"))
    suggested = yaml.safe_load(suggestion_text)["dataset"]
    for group, wordings in suggested.get("requests", {}).items():
        target = data["dataset"]["requests"].setdefault(group, {"train": [], "test": wordings.get("test", [])})
        target["train"] += wordings["train"]
    plans = {p["id"]: i for i, p in enumerate(data["dataset"]["plans"])}
    for entry in suggested.get("plans", []):
        if entry["id"] in plans:
            data["dataset"]["plans"][plans[entry["id"]]] = entry
        else:
            data["dataset"]["plans"].append({**entry, "memory": [{}]})
    return VehicleSpec.model_validate(data)


def test_report_gives_wrong_and_unsure_plans(spec: VehicleSpec) -> None:
    found = observations_from_report(REPORT, spec, threshold=50)
    assert [o.command for o in found] == [r["command"] for r in REPORT["results"][:3]]
    assert found[0].wrong and found[0].from_test_split and not found[1].from_test_split
    assert not found[2].wrong and found[2].cs == 30.0


def test_worst_batch_first_with_real_wrong_plan_as_previous(spec: VehicleSpec) -> None:
    found = suggest_examples(spec, observations_from_report(REPORT, spec, 50), source="r", top=5)
    assert [f.batch.id for f in found.findings] == ["inspect_search", "photograph"]
    text = render_suggestions(spec, found)
    data = yaml.safe_load(text)["dataset"]
    entry = next(p for p in data["plans"] if p["id"] == "inspect_search")
    previous = [c["previous"] for c in entry["corrections"]]
    assert previous == [["inspect anomaly"]]  # the spec's correction, merged with the drafted one
    texts = entry["corrections"][0]["clarifications"]
    assert (
        "no anomaly is known yet" in texts[0]
        and texts[-1] == "no, remember: No anomaly found yet. Vehicle in the water beside the hull."
    )
    photo = next(p for p in data["plans"] if p["id"] == "photograph")
    assert photo["clarification_ratio"] == 0.5  # 0.3 + 0.2: more confirming examples for an unsure batch
    assert data["requests"]["inspect"]["train"] == [
        "go and examine whatever anomaly there is on the hull",
        "look at the defect please",
    ]
    assert "test variation: reword it" in text


def test_suggestions_merge_into_a_valid_spec(spec: VehicleSpec) -> None:
    text = render_suggestions(spec, suggest_examples(spec, observations_from_report(REPORT, spec, 50), source="r"))
    new = merged(SPEC_FILE, text)
    assert "look at the defect please" in new.dataset.requests["inspect"].train


def test_session_log_corrections_use_the_operators_words(spec: VehicleSpec) -> None:
    events: list[dict[str, Any]] = [
        {"kind": "command", "text": "check the hull for damage"},
        {"kind": "plan", "prompt_kind": "classic", "tags": ["inspect anomaly"], "cs": 35.0},
        {
            "kind": "clarify",
            "answer": "no, nothing is known yet, sweep it first",
            "plan": ["inspect anomaly"],
            "cs": 35,
        },
        {"kind": "plan", "prompt_kind": "clarification", "tags": ["transect hull", "inspect anomaly"], "cs": 80.0},
        {"kind": "task_start", "tag": "transect hull"},
        {"kind": "task_result", "tag": "transect hull", "status": "SUCCESS"},
        {"kind": "command", "text": "snap it"},
        {"kind": "plan", "prompt_kind": "classic", "tags": ["photograph"], "cs": 40.0},
        {"kind": "clarify", "answer": "yes", "plan": ["photograph"], "cs": 40.0},
        {"kind": "plan", "prompt_kind": "clarification", "tags": ["photograph"], "cs": 45.0},
        {"kind": "task_start", "tag": "photograph"},
        {"kind": "command", "text": "tow the ship home"},
        {"kind": "plan", "prompt_kind": "classic", "tags": ["return to dock"], "cs": 20.0},
        {"kind": "clarify", "answer": "no", "plan": ["return to dock"], "cs": 20.0},
        {"kind": "plan", "prompt_kind": "clarification", "tags": ["abort"], "cs": 20.0},
        {"kind": "rephrase", "question": "Please rephrase"},
    ]
    found = observations_from_session(events, threshold=50)
    assert found[0] == Observation(
        "check the hull for damage",
        ("inspect anomaly",),
        ("transect hull", "inspect anomaly"),
        35.0,
        clarification="no, nothing is known yet, sweep it first",
    )
    assert found[1] == Observation("snap it", ("photograph",), ("photograph",), 40.0)
    assert found[2].expected is None and found[2].wrong
    suggestions = suggest_examples(spec, found, source="s")
    text = render_suggestions(spec, suggestions)
    assert "no, nothing is known yet, sweep it first" in text
    assert "'tow the ship home': last plan return to dock" in text
    merged(SPEC_FILE, text)


def test_a_plan_no_entry_expects_becomes_a_new_entry(spec: VehicleSpec) -> None:
    obs = [
        Observation(
            "dive and photograph",
            ("dive to depth",),
            ("dive to depth", "photograph"),
            30.0,
            "classic",
            "and photograph",
        )
    ]
    text = render_suggestions(spec, suggest_examples(spec, obs, source="s"))
    data = yaml.safe_load(text)["dataset"]
    assert data["plans"][0]["id"] == "new_dive_to_depth_photograph"
    assert data["requests"]["new_dive_to_depth_photograph"]["train"] == ["dive and photograph"]
    assert "TODO: add the memory states" in text
    merged(SPEC_FILE, text)


def test_nothing_wrong_says_so(spec: VehicleSpec) -> None:
    text = render_suggestions(spec, suggest_examples(spec, [], source="r"))
    assert "Nothing to suggest" in text and yaml.safe_load(text) == {"dataset": {}}


@pytest.mark.parametrize(
    ("content", "match"),
    [
        (None, "no evaluation report"),
        ("{not json", "invalid JSON"),
        ('{"results": 3}', "not an evaluation report"),
    ],
)
def test_bad_reports_are_refused(tmp_path: Path, content: str | None, match: str) -> None:
    if content is not None:
        (tmp_path / "report.json").write_text(content)
    with pytest.raises(SuggestError, match=match):
        read_report(tmp_path)


def test_cli_writes_the_file_and_never_the_spec(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "report.json").write_text(json.dumps(REPORT))
    out = tmp_path / "s.yaml"
    args = ["--plugins-dir", str(EXAMPLES), "suggest-examples", "hull_inspector", "--from-report", str(tmp_path)]
    assert main([*args, "--out", str(out)]) == 0
    assert "suggestions for 2 batches" in capsys.readouterr().out
    assert yaml.safe_load(out.read_text())["dataset"]["plans"][0]["id"] == "inspect_search"
    before = SPEC_FILE.read_text()
    assert main([*args, "--out", str(SPEC_FILE)]) == 1
    assert "is the vehicle spec" in capsys.readouterr().err
    assert SPEC_FILE.read_text() == before


@pytest.mark.parametrize(
    ("extra", "match"),
    [
        ([], "exactly one of --from-report"),
        (["--from-report", "r", "--from-session", "s"], "exactly one of --from-report"),
        (["--from-session", "missing"], "no session log"),
    ],
)
def test_cli_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str], extra: list[str], match: str) -> None:
    code = main(["--plugins-dir", str(EXAMPLES), "suggest-examples", "hull_inspector", *extra])
    assert code == 1 and match in capsys.readouterr().err


def test_cli_refuses_another_vehicles_report(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "report.json").write_text(json.dumps({**REPORT, "vehicle": "rami_poc"}))
    code = main(["--plugins-dir", str(EXAMPLES), "suggest-examples", "hull_inspector", "--from-report", str(tmp_path)])
    assert code == 1 and "report of 'rami_poc'" in capsys.readouterr().err


def test_mmf_error_root() -> None:
    assert issubclass(SuggestError, MmfError)
