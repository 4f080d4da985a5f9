"""build-dataset and new-vehicle write only what they own: foreign folders are refused, never emptied."""

from __future__ import annotations

import hashlib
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


@pytest.mark.parametrize(
    ("manifest", "message"),
    [
        (
            json.dumps({"owner": "new-vehicle", "files": []}),
            "was written by `mmf new-vehicle`, not `mmf build-dataset`",
        ),
        ('{"owner": "build-dataset", "files": [', "has a .mmf-manifest.json that cannot be read (Expecting value)"),
        ("[1, 2]", "has a .mmf-manifest.json without its list of files"),
        (json.dumps({"owner": "build-dataset", "files": "all"}), "has a .mmf-manifest.json without its list of files"),
        ("\x00\xff", "has a .mmf-manifest.json that cannot be read (UnicodeDecodeError)"),
    ],
    ids=["another_command", "cut_short", "not_an_object", "files_not_a_list", "not_text"],
)
def test_build_dataset_says_what_is_wrong_with_a_manifest_and_refuses(
    workspace: Path, capsys: pytest.CaptureFixture[str], manifest: str, message: str
) -> None:
    folder = workspace / "pkg"
    folder.mkdir()
    (folder / OWNER_MANIFEST).write_bytes(manifest.encode("latin-1"))
    (folder / "train.jsonl").write_text("{}\n")
    before = snapshot(workspace)
    result = run_cli(capsys, "build-dataset", str(SPEC), "--out", "pkg")
    assert_one_error_line(result, contains=message)
    assert "no .mmf-manifest" not in result.err  # a manifest that is there is never reported missing
    assert snapshot(workspace) == before


def test_build_dataset_fills_an_empty_folder_and_replaces_its_own_output(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (workspace / "ds").mkdir()
    assert run_cli(capsys, "build-dataset", str(SPEC), "--out", "ds", "--seed", "1").code == 0
    manifest = json.loads((workspace / "ds" / OWNER_MANIFEST).read_text())
    assert manifest["files"] == ["stats.json", "test.jsonl", "train.jsonl", "val.jsonl"]
    for name in manifest["files"]:  # the manifest records each file as it was written
        assert manifest["sha256"][name] == hashlib.sha256((workspace / "ds" / name).read_bytes()).hexdigest()
    assert run_cli(capsys, "build-dataset", str(SPEC), "--out", "ds", "--seed", "2").code == 0
    assert json.loads((workspace / "ds" / "stats.json").read_text())["seed"] == 2
    assert sorted(p.name for p in workspace.iterdir()) == ["ds", "home"]


def test_new_vehicle_force_replaces_only_its_own_folder(workspace: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert run_cli(capsys, "new-vehicle", "reef_scout").code == 0
    spec = workspace / "reef_scout" / "src" / "reef_scout" / "vehicle.yaml"
    assert spec.is_file()
    assert run_cli(capsys, "new-vehicle", "reef_scout", "--force").code == 0  # its own, unchanged: replaced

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


def test_new_vehicle_force_refuses_a_file_edited_since_and_the_flag_overwrites_it(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run_cli(capsys, "new-vehicle", "reef_scout").code == 0
    spec = workspace / "reef_scout" / "src" / "reef_scout" / "vehicle.yaml"
    written = spec.read_text()
    spec.write_text(written.replace("reef_scout", "reef_scout  # my edit", 1))  # the case: a user's edit
    before = snapshot(workspace)
    result = run_cli(capsys, "new-vehicle", "reef_scout", "--force")
    assert_one_error_line(result, contains="holds files changed since `mmf new-vehicle` wrote them")
    assert "src/reef_scout/vehicle.yaml" in result.err and "--force-overwrite-edits" in result.err
    assert snapshot(workspace) == before and "my edit" in spec.read_text()

    assert run_cli(capsys, "new-vehicle", "reef_scout", "--force-overwrite-edits").code == 0
    assert spec.read_text() == written
    assert run_cli(capsys, "new-vehicle", "reef_scout", "--force").code == 0  # its own again


@pytest.mark.parametrize("change", ["symlink", "folder", "same_size"])
def test_a_listed_file_replaced_by_anything_else_counts_as_edited(
    workspace: Path, capsys: pytest.CaptureFixture[str], change: str
) -> None:
    assert run_cli(capsys, "new-vehicle", "reef_scout").code == 0
    readme = workspace / "reef_scout" / "README.md"
    text = readme.read_text()
    readme.unlink()
    if change == "symlink":  # a hash must not follow it: the file it points to is the user's
        (workspace / "home" / "notes.md").write_text(text)
        readme.symlink_to(workspace / "home" / "notes.md")
    elif change == "folder":
        readme.mkdir()
    else:
        readme.write_text(text[:-1] + ("x" if text[-1] != "x" else "y"))
    before = snapshot(workspace)
    result = run_cli(capsys, "new-vehicle", "reef_scout", "--force")
    assert_one_error_line(result, contains="holds files changed since `mmf new-vehicle` wrote them (README.md)")
    assert snapshot(workspace) == before


def test_a_manifest_without_hashes_cannot_vouch_for_its_files(
    workspace: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run_cli(capsys, "new-vehicle", "reef_scout").code == 0
    manifest_path = workspace / "reef_scout" / OWNER_MANIFEST
    manifest = json.loads(manifest_path.read_text())
    del manifest["sha256"]  # as an earlier mmf wrote it
    manifest_path.write_text(json.dumps(manifest))
    result = run_cli(capsys, "new-vehicle", "reef_scout", "--force")
    assert_one_error_line(result, contains="from an older mmf, without the hashes that tell an edited file")
    assert run_cli(capsys, "new-vehicle", "reef_scout", "--force-overwrite-edits").code == 0
    assert "sha256" in json.loads(manifest_path.read_text())


def test_build_dataset_refuses_a_dataset_file_edited_since(workspace: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert run_cli(capsys, "build-dataset", str(SPEC), "--out", "ds").code == 0
    with (workspace / "ds" / "test.jsonl").open("a") as handle:
        handle.write('{"command": "my own hard case"}\n')
    before = snapshot(workspace)
    result = run_cli(capsys, "build-dataset", str(SPEC), "--out", "ds")
    assert_one_error_line(result, contains="holds files changed since `mmf build-dataset` wrote them (test.jsonl)")
    assert snapshot(workspace) == before
