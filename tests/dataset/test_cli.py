"""`mmf build-dataset`: the summary, the files, and bad input leaving nothing behind."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from mmframework.cli import main

from .conftest import write_spec


def test_rami_poc_prints_the_thesis_summary(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "rami"
    assert main(["build-dataset", "rami_poc", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "DATASETS GENERATED (rami_poc, seed 13, keyword filter on)" in printed
    for line in (
        "- Total examples: 2315",
        "- Unique output patterns: 22",
        "- Average examples per pattern: 105.2",
        "- Max examples per pattern: 300",
        "- Plan: 1. find yellow buoy 2. pass through: 100",
        "- Plan: 1. clear memory: 15",
        "- Total examples: 212",
        "- Total examples: 1320 (1.0 528, 0.5 264, 0.0 528)",
    ):
        assert line in printed.splitlines(), line
    assert sorted(p.name for p in out.iterdir()) == [
        ".mmf-manifest.json",
        "stats.json",
        "test.jsonl",
        "train.jsonl",
        "val.jsonl",
    ]


def test_options_reach_the_builder(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = write_spec(tmp_path)
    out = tmp_path / "toy"
    assert main(["build-dataset", str(spec), "--out", str(out), "--seed", "7", "--no-filter"]) == 0
    assert "DATASETS GENERATED (toy, seed 7, keyword filter off)" in capsys.readouterr().out
    stats = json.loads((out / "stats.json").read_text(encoding="utf-8"))
    assert (stats["seed"], stats["filtering"]) == (7, False)


def test_default_out_is_datasets_vehicle_under_cwd(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = write_spec(tmp_path)
    monkeypatch.chdir(tmp_path)
    assert main(["build-dataset", str(spec)]) == 0
    assert (tmp_path / "datasets" / "toy" / "train.jsonl").is_file()
    assert "wrote datasets/toy/" in capsys.readouterr().out


def test_rebuild_replaces_its_own_folder(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = write_spec(tmp_path)
    out = tmp_path / "toy"
    assert main(["build-dataset", str(spec), "--out", str(out), "--seed", "1"]) == 0
    assert main(["build-dataset", str(spec), "--out", str(out), "--seed", "2"]) == 0
    assert json.loads((out / "stats.json").read_text(encoding="utf-8"))["seed"] == 2
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_rebuild_refuses_a_folder_holding_a_file_it_did_not_write(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = write_spec(tmp_path)
    out = tmp_path / "toy"
    assert main(["build-dataset", str(spec), "--out", str(out), "--seed", "1"]) == 0
    (out / "notes.txt").write_text("mine")
    capsys.readouterr()
    assert main(["build-dataset", str(spec), "--out", str(out), "--seed", "2"]) == 1
    assert "holds files `mmf build-dataset` did not write (notes.txt)" in capsys.readouterr().err
    assert (out / "notes.txt").read_text() == "mine"
    assert json.loads((out / "stats.json").read_text(encoding="utf-8"))["seed"] == 1


@pytest.mark.parametrize(
    ("dataset", "message"),
    [
        ({"constraints": ["buoys > 5"]}, r"^error: dataset\.plans\.0\.memory\.0: no memory state satisfies"),
        # Constraints compile at load time, so the error names the spec's file and line.
        ({"constraints": ["buoys >"]}, r"^error: \S*toy\.yaml:\d+: dataset\.constraints\.0: syntax error"),
        (
            {"constraints": ["nonsense"]},
            r"^error: \S*toy\.yaml:\d+: dataset\.constraints\.0: .*nonsense. is undefined",
        ),
    ],
)
def test_bad_input_is_one_line_and_writes_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], dataset: dict[str, list[str]], message: str
) -> None:
    spec = write_spec(tmp_path, **dataset)
    out = tmp_path / "never"
    assert main(["build-dataset", str(spec), "--out", str(out)]) == 1
    captured = capsys.readouterr()
    assert captured.out == ""
    assert len(captured.err.splitlines()) == 1
    assert "Traceback" not in captured.err
    assert re.search(message, captured.err), captured.err
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["toy.yaml"]


def test_unknown_vehicle(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["build-dataset", "no_such_vehicle", "--out", str(tmp_path / "x")]) == 1
    err = capsys.readouterr().err
    assert err.startswith("error: unknown vehicle 'no_such_vehicle' (known: ")
    assert len(err.splitlines()) == 1
    assert not (tmp_path / "x").exists()


def test_out_is_a_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = write_spec(tmp_path)
    (tmp_path / "taken").write_text("mine")
    assert main(["build-dataset", str(spec), "--out", str(tmp_path / "taken")]) == 1
    assert "taken: exists and is not a folder" in capsys.readouterr().err
    assert (tmp_path / "taken").read_text() == "mine"
