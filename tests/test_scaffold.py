"""`mmf new-vehicle` renders a plugin that loads through --plugins-dir and validates."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from mmframework.cli import main


def test_scaffolded_vehicle_validates_and_its_tests_pass(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["new-vehicle", "reef_scout", "--dir", str(tmp_path)]) == 0
    root = tmp_path / "reef_scout"
    assert (root / "pyproject.toml").read_text().count('reef_scout = "reef_scout.plugin"') == 1
    # The spec's $schema is relative and names the schema written beside the plugin: it moves with it.
    spec_file = root / "src" / "reef_scout" / "vehicle.yaml"
    first = spec_file.read_text().splitlines()[0]
    assert first == "# yaml-language-server: $schema=../../vehicle.schema.json"
    schema = json.loads((spec_file.parent / "../../vehicle.schema.json").resolve().read_text())
    assert schema["$id"].endswith("vehicle.schema.json") and "operations" in schema["properties"]
    assert main(["--plugins-dir", str(tmp_path), "validate", "reef_scout"]) == 0
    assert "reef_scout: 3 operations" in capsys.readouterr().out
    out = tmp_path / "dataset"
    assert main(["--plugins-dir", str(tmp_path), "build-dataset", "reef_scout", "--out", str(out)]) == 0
    assert "DATASETS GENERATED" in capsys.readouterr().out
    assert (out / "train.jsonl").read_text().count("\n") > 0
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(root / "tests")],
        capture_output=True,
        text=True,
        cwd=root,
    )
    assert result.returncode == 0, result.stdout + result.stderr


def test_existing_folder_is_refused_and_left_alone(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "taken").mkdir()
    (tmp_path / "taken" / "keep.txt").write_text("mine")
    assert main(["new-vehicle", "taken", "--dir", str(tmp_path)]) == 1
    assert "already exists" in capsys.readouterr().err
    assert (tmp_path / "taken" / "keep.txt").read_text() == "mine"


def test_bad_name_leaves_nothing(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["new-vehicle", "Bad-Name", "--dir", str(tmp_path)]) == 1
    assert list(tmp_path.iterdir()) == []
