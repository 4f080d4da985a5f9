"""Output paths fail as one line before any work, files get the usual mode, and messages say the right thing."""

from __future__ import annotations

import os
import stat
from collections.abc import Iterator
from pathlib import Path

import pytest

from .conftest import assert_one_error_line, run_cli, snapshot


@pytest.fixture
def workspace(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MMF_CACHE_DIR", str(tmp_path / "cache"))
    (tmp_path / "a_file").write_text("x")
    (tmp_path / "a_folder").mkdir()
    old = os.umask(0o022)
    try:
        yield tmp_path
    finally:
        os.umask(old)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["schema", "--out", "/proc/mmf.schema.json"], "cannot write a file in /proc"),
        (["schema", "--out", "a_file/schema.json"], "a_file is a file, not a folder"),
        (["schema", "--out", "a_folder"], "is a folder"),
        (["schema", "--out", ""], "not a file name"),
        (["tree", "rami_poc", "--dot", "a_file/trees.dot"], "a_file is a file, not a folder"),
        (["tree", "rami_poc", "--dot", "a_folder"], "is a folder"),
        (["tree", "rami_poc", "--dot", "/proc/trees.dot"], "cannot write a file in /proc"),
        (["send", "zeno_ros", "make move A", "--plot", "a_file/map.png"], "a_file is a file, not a folder"),
        (["send", "zeno_ros", "make move A", "--plot", "a_folder"], "is a folder"),
        (["send", "rami_poc", "find yellow buoy", "--bag", "x.txt"], "a bag is a .bag, .mcap or .db3 file"),
        (["send", "rami_poc", "find yellow buoy", "--bag", "a_file/run.mcap"], "a_file is a file, not a folder"),
        (["run", "rami_poc", "--report", "a_file/r.json", "--session-dir", "s"], "a_file is a file, not a folder"),
        (["run", "rami_poc", "--plot", "a_folder", "--session-dir", "s"], "is a folder"),
        (["plan", "rami_poc", "go", "--adapter", "a_folder"], "holds no metadata.json"),
        (["plan", "rami_poc", "go", "--adapter", "no_such_folder"], "does not exist"),
    ],
)
def test_unusable_output_paths_are_one_line_and_leave_nothing(
    workspace: Path, capsys: pytest.CaptureFixture[str], args: list[str], message: str
) -> None:
    before = snapshot(workspace)
    result = run_cli(capsys, *args)
    assert_one_error_line(result, contains=message)
    assert "MMF_CACHE_DIR" not in result.err
    assert snapshot(workspace) == before


def test_schema_and_dot_files_get_the_usual_mode(workspace: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert run_cli(capsys, "schema", "--out", "out/vehicle.schema.json").code == 0
    assert run_cli(capsys, "tree", "rami_poc", "--dot", "out/trees.dot").code == 0
    for name in ("vehicle.schema.json", "trees.dot"):
        assert stat.S_IMODE((workspace / "out" / name).stat().st_mode) == 0o644, name


def test_fifo_and_device_bags_are_not_called_empty(workspace: Path, capsys: pytest.CaptureFixture[str]) -> None:
    os.mkfifo(workspace / "pipe.bag")
    (workspace / "zero.mcap").symlink_to("/dev/zero")
    (workspace / "empty.bag").write_bytes(b"")
    pipe = run_cli(capsys, "ingest-bag", "pipe.bag")
    assert_one_error_line(pipe, contains="named pipe (FIFO)")
    zero = run_cli(capsys, "ingest-bag", "zero.mcap")
    assert_one_error_line(zero, contains="character device")
    assert "empty" not in pipe.err + zero.err
    assert_one_error_line(run_cli(capsys, "ingest-bag", "empty.bag"), contains="Bag file is empty (0 bytes)")


def test_ingest_bag_for_rami_prints_only_rami_memory_fields(
    workspace: Path, capsys: pytest.CaptureFixture[str], fixture_bags: Path
) -> None:
    result = run_cli(capsys, "ingest-bag", str(fixture_bags / "ros1" / "embag_test_2.bag"), "--vehicle", "rami_poc")
    assert result.code == 0, result.err
    update = result.out.split("Memory update", 1)[1]
    assert "buoys_found" not in update and "completed_missions" not in update
    assert "rami_poc has no memory field buoys_found, completed_missions" in result.out


def test_an_unexpected_exception_is_one_line_and_traceback_shows_it(
    workspace: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    from mmframework.cli import main

    def broken() -> str:
        raise RuntimeError("boom\nand a second line " + "z" * 5000)

    monkeypatch.setattr("mmframework.spec.schema.schema_text", broken)
    result = run_cli(capsys, "schema", "--out", "s.json")
    assert_one_error_line(result, contains="RuntimeError: boom and a second line")
    assert "--traceback" in result.err
    with pytest.raises(RuntimeError, match="boom"):
        main(["--traceback", "schema", "--out", "s.json"])
    assert not (workspace / "s.json").exists()


def test_validate_names_a_symlink_loop(workspace: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (workspace / "loop.yaml").symlink_to("loop.yaml")
    assert_one_error_line(run_cli(capsys, "validate", "loop.yaml"), contains="loop.yaml: spec file is a symlink loop")
