"""`mmf train`, `mmf plan` and `mmf evaluate` end to end.

The fast tests use the torch-free lookup backend from a local plugin; the slow one trains the real
embedded default backend for one epoch on the toy vehicle.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from mmframework.cli import main
from mmframework.testing.lookup import LookupBackend

TOY_SPEC = Path(__file__).resolve().parents[1] / "confidence" / "toy_vehicle.yaml"

PLUGIN = f"""
from pathlib import Path

import mmframework
from mmframework.testing.lookup import LookupBackend


@mmframework.hookimpl
def mmf_register_vehicles(register):
    register("toy_gate", Path({str(TOY_SPEC)!r}))


@mmframework.hookimpl
def mmf_register_model_backends(register):
    register("lookup", LookupBackend)
"""


@pytest.fixture
def mmf(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]):  # type: ignore[no-untyped-def]
    """Run `mmf` with a local plugin and a private model cache; returns (exit code, stdout, stderr)."""
    plugins = tmp_path / "plugins"
    plugins.mkdir()
    (plugins / "toy_plugin.py").write_text(PLUGIN, encoding="utf-8")
    monkeypatch.setenv("MMF_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv("MMF_PLUGINS_DIR", str(plugins))
    monkeypatch.chdir(tmp_path)

    def run(*args: str) -> tuple[int, str, str]:
        code = main(list(args))
        captured = capsys.readouterr()
        return code, captured.out, captured.err

    return run


def test_train_prints_the_table_and_is_a_noop_the_second_time(mmf) -> None:  # type: ignore[no-untyped-def]
    code, out, _ = mmf("train", "toy_gate", "--epochs", "2")
    assert code == 0
    assert "trainable parameters:" in out and " of " in out
    assert "Epoch (Step)" in out and "Sequence Accuracy" in out
    assert "training curves:" in out
    folder = Path(out.split("model folder: ")[1].split("\n")[0])
    assert (folder / "metadata.json").is_file() and (folder / "training_curves.png").is_file()
    meta = json.loads((folder / "metadata.json").read_text())
    assert meta["overrides"] == {"epochs": 2}
    assert set(meta["versions"]) == {"torch", "transformers", "peft", "mmframework"}
    code, out, _ = mmf("train", "toy_gate", "--epochs", "2")
    assert code == 0
    assert "up to date:" in out and "model folder" not in out


def test_overrides_train_a_separate_model(mmf, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    assert mmf("train", "toy_gate", "--epochs", "1")[0] == 0
    assert mmf("train", "toy_gate", "--epochs", "1", "--examples-per-batch", "4")[0] == 0
    assert len(list((tmp_path / "cache").glob("toy_gate-*"))) == 2


def test_a_refit_trains_once_on_validation_too_and_keeps_the_last_epoch(mmf, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    spec = yaml.safe_load(TOY_SPEC.read_text(encoding="utf-8"))
    spec["model"].setdefault("training", {})["refit_with_validation"] = True
    refit_file = tmp_path / "toy_refit.yaml"
    refit_file.write_text(yaml.safe_dump(spec), encoding="utf-8")
    code, out, err = mmf("train", str(refit_file), "--epochs", "2")
    assert code == 0 and err.count("done in") == 1  # one run, no chooser run before it
    refit_folder = Path(out.split("model folder: ")[1].split("\n")[0])
    meta_refit = json.loads((refit_folder / "metadata.json").read_text())
    validation = meta_refit["refit"]["validation_examples"]
    assert meta_refit["refit"]["kept_epoch"] == 2 and validation > 0
    assert f"refit: the {validation} validation examples train too; epoch 2 (the last) is kept" in out
    assert "kept epoch: 2" in out and "no validation figures" in out
    rows = [line.split() for line in out.splitlines() if line.startswith(("1 (", "2 ("))]
    assert len(rows) == 2 and all(row[-4:] == ["-", "-", "-", "-"] for row in rows)
    code, out, _ = mmf("train", "toy_gate", "--epochs", "2")  # the registered spec without the flag: its own model
    usual_folder = Path(out.split("model folder: ")[1].split("\n")[0])
    meta_usual = json.loads((usual_folder / "metadata.json").read_text())
    assert code == 0 and usual_folder != refit_folder
    assert meta_refit["examples"]["train"] == meta_usual["examples"]["train"] + meta_usual["examples"]["val"]
    assert meta_refit["examples"]["val"] == 0


def test_plan_without_a_model_says_how_to_train(mmf) -> None:  # type: ignore[no-untyped-def]
    code, _, err = mmf("plan", "toy_gate", "surface")
    assert code == 1
    assert "run `mmf train toy_gate`" in err


def test_plan_json_with_confidence(mmf, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    assert mmf("train", "toy_gate")[0] == 0
    memory = tmp_path / "memory.json"
    memory.write_text(json.dumps({"buoys_found": 2}))
    code, out, _ = mmf("plan", "toy_gate", "pass through the gate", "--memory", str(memory), "--confidence", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["plan"] == "pass through"
    assert {"oc", "src", "cs", "decision", "decision_score", "decision_threshold"} <= set(data)
    assert "needs_clarification" not in data  # the decision is the only verdict
    assert 0 <= data["cs"] <= 100


def test_plan_verbose_prints_the_prompt(mmf) -> None:  # type: ignore[no-untyped-def]
    assert mmf("train", "toy_gate")[0] == 0
    code, out, _ = mmf("plan", "toy_gate", "surface", "--verbose", "--confidence")
    assert code == 0
    assert "Command: surface" in out and "plan: surface" in out and "CS " in out


def test_evaluate_writes_json_markdown_and_png(mmf, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    assert mmf("train", "toy_gate")[0] == 0
    code, out, _ = mmf("evaluate", "toy_gate", "--out", str(tmp_path / "report"))
    assert code == 0
    assert "DETAILED METRICS REPORT" in out and "invented tags: constrained 0, unconstrained" in out
    for name in ("report.json", "report.md", "batches.png", "confidence.png", "calibration.png"):
        assert (tmp_path / "report" / name).is_file(), name
    report = json.loads((tmp_path / "report" / "report.json").read_text())
    assert report["count"] == len(report["results"]) > 0
    assert report["loss"] is not None  # the lookup planner offers score()
    assert report["calibration"]["auroc"].keys() == {"cs", "oc", "src"}


def test_evaluate_a_development_set_the_spec_names(mmf, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    assert mmf("train", "toy_gate")[0] == 0
    # The same spec with a data section: not hashed, so the model trained above is the one found.
    spec = tmp_path / "split" / "vehicle.yaml"
    (spec.parent / "data").mkdir(parents=True)
    (spec.parent / "data" / "dev.jsonl").write_text(json.dumps({"command": "surface", "expected": ["surface"]}) + "\n")
    spec.write_text(TOY_SPEC.read_text(encoding="utf-8") + "data:\n  dev_sets:\n    dev: {file: data/dev.jsonl}\n")
    code, _, _ = mmf("evaluate", str(spec), "--dev-set", "dev", "--no-confidence", "--out", "r")
    assert code == 0
    assert json.loads((tmp_path / "r" / "report.json").read_text())["count"] == 1
    code, _, err = mmf("evaluate", str(spec), "--dev-set", "hard", "--no-confidence")
    assert code == 1 and "has no development set 'hard' (known: dev)" in err


def test_evaluate_external_test_file_without_confidence(mmf, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    assert mmf("train", "toy_gate")[0] == 0
    cases = tmp_path / "cases.jsonl"
    cases.write_text(
        json.dumps({"command": "surface", "expected": ["surface"]})
        + "\n"
        + json.dumps(
            {
                "command": "cross the gate",
                "memory": {"buoys_found": 0},
                "expected": ["find yellow buoy", "find yellow buoy", "pass through"],
            }
        )
        + "\n"
    )
    code, _, _ = mmf("evaluate", "toy_gate", "--test-file", str(cases), "--no-confidence", "--out", "r")
    assert code == 0
    report = json.loads((tmp_path / "r" / "report.json").read_text())
    assert report["count"] == 2 and report["calibration"] is None
    assert report["context"]["context_dependent"]["count"] == 1
    assert not (tmp_path / "r" / "confidence.png").exists()


def test_interrupted_training_says_how_to_resume(mmf, monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    def interrupted(*args: object, **kwargs: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(LookupBackend, "train", interrupted)
    _, _, err = mmf("train", "toy_gate", "--epochs", "3")
    # The exit code (130) is not checked: `mmframework.cli.main` drops the code typer returns for Exit.
    assert "mmf train toy_gate --resume --epochs 3" in err
    assert not any((tmp_path / "cache").glob("toy_gate-*/metadata.json"))


@pytest.mark.slow
def test_real_default_backend_end_to_end(mmf, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    spec = TOY_SPEC.read_text().replace("backend: lookup", "backend: minilm-seq2seq")
    real = tmp_path / "toy_real.yaml"
    real.write_text(spec)
    code, _, err = mmf("train", str(real), "--epochs", "1", "--examples-per-batch", "8")
    assert code == 0, err
    code, out, _ = mmf("plan", str(real), "pass through the gate", "--confidence", "--json")
    assert code == 0
    data = json.loads(out)
    assert set(data["tags"]) <= {"find yellow buoy", "pass through", "catch ring", "surface", "skip"}
    assert 0 <= data["cs"] <= 100
    code, out, _ = mmf("evaluate", str(real), "--out", "rep")
    assert code == 0
    assert (tmp_path / "rep" / "report.json").is_file()


def test_the_epoch_table_shows_plan_accuracy_and_a_dash_for_older_histories() -> None:
    from mmframework.cli.model import epoch_table

    row = {"epoch": 1, "steps": 4, "train_loss": 0.5, "val_loss": 0.4, "token_accuracy": 0.9, "sequence_accuracy": 0.8}
    lines = epoch_table([{**row, "plan_accuracy": 0.875}, {**row, "epoch": 2}]).splitlines()
    assert lines[0].split()[-2:] == ["Plan", "Accuracy"]
    assert lines[1].split()[-2:] == ["0.8000", "0.8750"] and lines[2].split()[-2:] == ["0.8000", "-"]


def test_the_epoch_table_of_a_refit_shows_dashes_for_the_validation_figures_it_has_none_of() -> None:
    from mmframework.cli.model import epoch_table

    row = {"epoch": 1, "steps": 4, "train_loss": 0.5, "val_loss": 0.0, "token_accuracy": 0.0, "sequence_accuracy": 0.0}
    line = epoch_table([{**row, "plan_accuracy": 0.0}], validated=False).splitlines()[1]
    assert line.split() == ["1", "(4)", "0.5000", "-", "-", "-", "-"]


def test_plan_json_shows_the_decision_and_its_reasons(mmf) -> None:  # type: ignore[no-untyped-def]
    assert mmf("train", "toy_gate")[0] == 0
    code, out, _ = mmf("plan", "toy_gate", "surface", "--confidence", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["decision"] in {"execute", "clarify", "skip"}
    assert data["decision_scheme"] == "thesis" and data["decision_threshold"] == 50.0
    assert data["decision_score"] == pytest.approx(data["cs"])
    assert all({"code", "text"} == set(r) for r in data["reasons"])
    assert 0.99 <= data["similarity"] <= 1.0  # "surface" is a training command
    code, out, _ = mmf("plan", "toy_gate", "what is the weather like tomorrow", "--json")
    assert json.loads(out)["similarity"] < 0.6


def test_calibrate_stores_the_fit_that_plan_and_evaluate_use(mmf, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    assert mmf("train", "toy_gate")[0] == 0
    code, _, err = mmf("plan", "toy_gate", "surface", "--decision", "fitted")
    assert code == 1 and "run `mmf calibrate toy_gate`" in err
    code, out, _ = mmf("calibrate", "toy_gate")
    assert code == 0, out
    assert "fitted on" in out and "validation split" in out and "decision.json" in out
    (folder,) = (tmp_path / "cache").glob("toy_gate-*")
    fit = json.loads((folder / "decision.json").read_text())
    assert fit["features"] == ["oc", "src", "similarity"] and len(fit["weights"]) == 4
    code, out, _ = mmf("plan", "toy_gate", "surface", "--confidence", "--json", "--decision", "fitted")
    assert code == 0 and json.loads(out)["decision_threshold"] == pytest.approx(fit["threshold"])
    code, _, _ = mmf("evaluate", "toy_gate", "--decision", "fitted", "--out", str(tmp_path / "report"))
    report = json.loads((tmp_path / "report" / "report.json").read_text())
    assert code == 0 and report["decisions"]["policy"]["scheme"] == "fitted"
    assert all(r["decision"] in {"execute", "clarify", "skip"} for r in report["results"])
    assert "## DECISIONS" in (tmp_path / "report" / "report.md").read_text()


# Development cases of the toy vehicle: two in-domain, one out-of-domain.
TOY_DEV_CASES = [
    {"command": "surface", "expected": ["surface"]},
    {"command": "catch the ring", "expected": ["catch ring"]},
    {"command": "tell me a joke", "expected": ["skip"]},
]


def _write_cases(path: Path, cases: list[dict[str, object]]) -> None:
    path.write_text("".join(json.dumps(c) + "\n" for c in cases))


def test_the_decision_fits_on_a_development_set_named_in_the_spec(mmf, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    data = yaml.safe_load(TOY_SPEC.read_text())
    data["confidence"] |= {"decision": "fitted", "fit_on": "toy_dev"}
    data["data"] = {"dev_sets": {"toy_dev": {"file": "dev/toy.jsonl"}, "toy_small": {"file": "dev/small.jsonl"}}}
    spec = tmp_path / "named_toy.yaml"
    spec.write_text(yaml.safe_dump(data))
    (tmp_path / "dev").mkdir()
    _write_cases(tmp_path / "dev" / "toy.jsonl", TOY_DEV_CASES)
    _write_cases(tmp_path / "dev" / "small.jsonl", TOY_DEV_CASES[1:])
    code, out, err = mmf("train", str(spec))
    assert code == 0, err
    assert "fitting the decision" in out and "of 3 cases in" in out and "toy.jsonl" in out  # fit_on by name
    code, out, err = mmf("calibrate", str(spec), "--dev-set", "toy_small")
    assert code == 0 and "of 2 cases in" in out and "small.jsonl" in out, err
    code, _, err = mmf("calibrate", str(spec), "--dev-set", "nope")
    assert code == 1 and "has no development set 'nope' (known: toy_dev, toy_small)" in err
    data["confidence"]["fit_on"] = "toy_dve"
    spec.write_text(yaml.safe_dump(data))
    code, _, err = mmf("calibrate", str(spec))
    assert code == 1 and "confidence.fit_on 'toy_dve' is neither a development set (known: toy_dev" in err
    code, _, err = mmf("calibrate", str(spec), "--dev-set", "toy_dev", "--dev", str(tmp_path / "dev" / "toy.jsonl"))
    assert code == 1 and "give --dev or --dev-set, not both" in err


def test_train_fits_the_decision_when_the_spec_asks(mmf, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    data = yaml.safe_load(TOY_SPEC.read_text())
    data["confidence"] |= {"decision": "fitted", "fit_on": "dev.jsonl"}
    spec = tmp_path / "fitted_toy.yaml"
    spec.write_text(yaml.safe_dump(data))
    _write_cases(tmp_path / "dev.jsonl", TOY_DEV_CASES)
    code, out, err = mmf("train", str(spec))
    assert code == 0, err
    assert "fitting the decision" in out and "dev.jsonl" in out
    code, out, _ = mmf("plan", str(spec), "surface", "--confidence", "--json")
    assert code == 0 and json.loads(out)["decision_scheme"] == "fitted"


def test_a_novelty_limit_under_the_thesis_scheme_asks_before_novel_requests(mmf, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    data = yaml.safe_load(TOY_SPEC.read_text())
    data["data"] = {"dev_sets": {"toy_dev": {"file": "dev/toy.jsonl"}}}
    spec = tmp_path / "novel_toy.yaml"
    spec.write_text(yaml.safe_dump(data))
    (tmp_path / "dev").mkdir()
    cases = [*TOY_DEV_CASES, {"command": "rise to the top", "expected": ["surface"]}]
    _write_cases(tmp_path / "dev" / "toy.jsonl", cases)
    assert mmf("train", str(spec))[0] == 0
    code, out, err = mmf("calibrate", str(spec), "--novelty-only", "--novel-share", "0.4")
    assert code == 0, err
    # Two in-domain dev commands are training phrasings (similarity 1) and one is not: the limit is its
    # similarity, which asks none of them (a request asks below the limit) and the joke, far from every command.
    assert "share 40.0% of 3 in-domain development requests" in out
    assert "asks: 0 of 3 in-domain, 1 of 1 out-of-domain requests" in out
    limit = float(out.split("novelty limit ")[1].split()[0])
    assert 0.2 < limit < 0.95
    # The thesis scheme reads the stored limit when the spec says 'fitted': a training phrasing is not novel.
    data["confidence"]["novelty_limit"] = "fitted"
    spec.write_text(yaml.safe_dump(data))
    code, out, _ = mmf("plan", str(spec), "surface", "--confidence", "--json")
    plan = json.loads(out)
    assert code == 0 and plan["similarity"] > 0.99 and "novel_request" not in {r["code"] for r in plan["reasons"]}
    code, out, _ = mmf("evaluate", str(spec), "--test-file", str(tmp_path / "dev" / "toy.jsonl"), "--out", "r")
    assert code == 0 and json.loads((tmp_path / "r" / "report.json").read_text())["decisions"]["policy"][
        "novelty_limit"
    ] == pytest.approx(limit, abs=1e-3)
    for stored in (tmp_path / "cache").glob("*/novelty_limit.json"):
        stored.unlink()
    code, _, err = mmf("plan", str(spec), "surface", "--confidence")
    assert code == 1 and "no fitted novelty limit in" in err and "mmf calibrate" in err and "--novelty-only" in err


def test_train_fits_the_novelty_limit_when_the_spec_asks(mmf, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    data = yaml.safe_load(TOY_SPEC.read_text())
    data["confidence"] |= {"novelty_limit": "fitted", "novelty_share": 0.5}
    data["data"] = {"dev_sets": {"toy_dev": {"file": "dev/toy.jsonl"}}}
    spec = tmp_path / "fitted_novelty_toy.yaml"
    spec.write_text(yaml.safe_dump(data))
    (tmp_path / "dev").mkdir()
    _write_cases(tmp_path / "dev" / "toy.jsonl", TOY_DEV_CASES)
    code, out, err = mmf("train", str(spec))
    assert code == 0, err
    assert "fitted on the development sets" in out and "novelty limit 1.000 (share 50.0% of 2 in-domain" in out
