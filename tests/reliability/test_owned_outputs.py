"""build-dataset and new-vehicle write only what they own: foreign folders are refused, never emptied."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mmframework.fileio import OWNER_MANIFEST

from .conftest import assert_one_error_line, run_cli, snapshot

SPEC = Path(__file__).resolve().parent / "toy_vehicle.yaml"


@pytest.fixture
def workspace(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A current folder that looks like a user's: a home-like folder full of files beside the spec."""
    monkeypatch.chdir(tmp_path)
    home = tmp_path / "home"
    (home / "documents").mkdir(parents=True)
    (home / "documents" / "thesis.tex").write_text("years of work")
    (home / ".bashrc").write_text("export X=1")
    return tmp_path


@pytest.mark.parametrize(
    ("out", "message"),
    [
        ("home", "was not written by `mmf build-dataset`"),
        ("home/documents", "was not written by `mmf build-dataset`"),
        (".", "current folder"),
        ("", "current folder"),
        ("..", "current folder"),
        ("/", "root"),
        ("/proc", "was not written by `mmf build-dataset`"),
        ("/proc/mmf-dataset", "cannot create a folder in /proc"),
        ("home/.bashrc", "exists and is not a folder"),
        ("home/.bashrc/inside", "home/.bashrc is a file, not a folder"),
    ],
)
def test_build_dataset_refuses_folders_it_does_not_own(
    workspace: Path, capsys: pytest.CaptureFixture[str], out: str, message: str
) -> None:
    before = snapshot(workspace)
    result = run_cli(capsys, "build-dataset", str(SPEC), "--out", out)
    assert_one_error_line(result, contains=message)
    assert snapshot(workspace) == before  # no stray .old or .tmp folder either


def test_build_dataset_refuses_a_folder_whose_manifest_names_another_command(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = workspace / "pkg"
    folder.mkdir()
    (folder / OWNER_MANIFEST).write_text(json.dumps({"owner": "new-vehicle", "files": []}))
    before = snapshot(workspace)
    assert_one_error_line(run_cli(capsys, "build-dataset", str(SPEC), "--out", "pkg"), contains="no .mmf-manifest")
    assert snapshot(workspace) == before


def test_build_dataset_fills_an_empty_folder_and_replaces_its_own_output(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (workspace / "ds").mkdir()
    assert run_cli(capsys, "build-dataset", str(SPEC), "--out", "ds", "--seed", "1").code == 0
    manifest = json.loads((workspace / "ds" / OWNER_MANIFEST).read_text())
    assert manifest["files"] == ["stats.json", "test.jsonl", "train.jsonl", "val.jsonl"]
    assert run_cli(capsys, "build-dataset", str(SPEC), "--out", "ds", "--seed", "2").code == 0
    assert json.loads((workspace / "ds" / "stats.json").read_text())["seed"] == 2
    assert sorted(p.name for p in workspace.iterdir()) == ["ds", "home"]


def test_new_vehicle_force_replaces_only_its_own_folder(workspace: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert run_cli(capsys, "new-vehicle", "reef_scout").code == 0
    spec = workspace / "reef_scout" / "src" / "reef_scout" / "vehicle.yaml"
    assert spec.is_file()
    spec.write_text("edited")
    assert run_cli(capsys, "new-vehicle", "reef_scout", "--force").code == 0
    assert spec.read_text() != "edited"  # its own file is rewritten

    (workspace / "reef_scout" / "notes.md").write_text("mine")
    before = snapshot(workspace)
    result = run_cli(capsys, "new-vehicle", "reef_scout", "--force")
    assert_one_error_line(result, contains="did not write (notes.md)")
    assert snapshot(workspace) == before


def test_new_vehicle_force_refuses_a_folder_it_never_wrote(workspace: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (workspace / "reef_scout").mkdir()
    (workspace / "reef_scout" / "keep.txt").write_text("mine")
    before = snapshot(workspace)
    assert_one_error_line(run_cli(capsys, "new-vehicle", "reef_scout", "--force"), contains="was not written by")
    assert snapshot(workspace) == before


@pytest.mark.parametrize(
    ("name", "message"),
    [
        ("a" * 300, "300 characters long"),
        ("class", "Python keyword"),
        ("import", "Python keyword"),
        ("match", "Python keyword"),
        ("os", "shadows the installed Python module 'os'"),
        ("builtins", "taken by a loaded vehicle or plugin"),  # the built-in plugin, and a module
        ("json", "shadows the installed Python module"),
        ("mmframework", "shadows the installed Python module"),
        ("pytest", "shadows the installed Python module"),
        ("zeno_ros", "taken by a loaded vehicle or plugin"),
        ("rami_poc", "taken by a loaded vehicle or plugin"),
        ("Bad-Name", "must be lowercase letters"),
    ],
)
def test_new_vehicle_refuses_names_that_cannot_be_a_package(
    workspace: Path, capsys: pytest.CaptureFixture[str], name: str, message: str
) -> None:
    before = snapshot(workspace)
    assert_one_error_line(run_cli(capsys, "new-vehicle", name), contains=message)
    assert snapshot(workspace) == before


@pytest.mark.parametrize(
    ("directory", "message"),
    [
        ("/proc", "cannot create a folder in /proc"),
        ("home/.bashrc", "exists and is not a folder"),
    ],
)
def test_new_vehicle_refuses_unusable_parent_folders(
    workspace: Path, capsys: pytest.CaptureFixture[str], directory: str, message: str
) -> None:
    before = snapshot(workspace)
    assert_one_error_line(run_cli(capsys, "new-vehicle", "reef_scout", "--dir", directory), contains=message)
    assert snapshot(workspace) == before
