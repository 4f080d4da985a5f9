"""A corpus of malformed specs: `mmf validate` (and the commands that load a spec) reject each with one line.

Each file in ``specs/`` starts with ``# expect: REGEX``, the fragment its error line must hold, and may name
more commands (``# commands: validate build-dataset tree``): the ones that used to fail later, hang or
crash on it (issue 27). Every command must exit 1 with one stderr line, no traceback, write nothing, and
finish within a generous bound (an alarm, against hangs; not a timing).
"""

from __future__ import annotations

import os
import re
import signal
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest

from mmframework.cli import main

SPECS = Path(__file__).resolve().parent / "specs"
CORPUS = sorted(SPECS.glob("*.yaml"))
BASE = Path(__file__).resolve().parents[1] / "spec" / "valid_base.yaml"
HANG_BOUND_S = 60


def _header(path: Path) -> tuple[str, list[str]]:
    lines = path.read_bytes().split(b"\n")[:3]
    texts = [line.decode("utf-8", errors="replace") for line in lines]
    assert texts[0].startswith("# expect: "), path.name
    commands = ["validate"]
    for text in texts[1:]:
        if text.startswith("# commands: "):
            commands = text.removeprefix("# commands: ").split()
    return texts[0].removeprefix("# expect: "), commands


@contextmanager
def _hang_bound(seconds: int) -> Iterator[None]:
    def fail(signum: int, frame: object) -> None:
        raise TimeoutError(f"still running after {seconds} s")

    previous = signal.signal(signal.SIGALRM, fail)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def _run(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    with _hang_bound(HANG_BOUND_S):
        code = main(args)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def _command_line(command: str, spec: Path, out: Path) -> list[str]:
    if command == "build-dataset":
        return ["build-dataset", str(spec), "--out", str(out)]
    return [command, str(spec)]


def _assert_one_error_line(code: int, out: str, err: str, expected: str) -> None:
    assert code == 1, (out, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1, err[:2000]
    assert "Traceback" not in err
    assert re.search(expected, lines[0]), lines[0][:2000]
    assert len(lines[0]) < 1500, "an error line quotes at most about 200 characters of a value"


def test_the_corpus_has_at_least_fifty_specs() -> None:
    assert len(CORPUS) >= 50


@pytest.mark.parametrize("path", CORPUS, ids=[p.stem for p in CORPUS])
def test_each_malformed_spec_is_one_error_line(
    path: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    expected, commands = _header(path)
    monkeypatch.chdir(tmp_path)
    for command in commands:
        out = tmp_path / "out"
        code, stdout, err = _run(_command_line(command, path, out), capsys)
        _assert_one_error_line(code, stdout, err, expected)
        assert stdout == ""
        assert not out.exists(), f"{command} wrote {out}"
    assert list(tmp_path.iterdir()) == []


def _special_path(tmp_path: Path, kind: str) -> Path:
    path = tmp_path / "vehicle.yaml"
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "dev_zero":
        path.symlink_to("/dev/zero")
    elif kind == "folder":
        path.mkdir()
    elif kind == "symlink_loop":
        path.symlink_to(path)
    elif kind == "huge_file":
        with path.open("wb") as handle:
            handle.truncate(64 * 1024 * 1024)
    elif kind == "huge_name":
        # A 5 MB vehicle.name: the error line must stay short.
        path.write_text(BASE.read_text().replace("name: demo", "name: " + "n" * 5_000_000, 1), encoding="utf-8")
    return path


SPECIAL = {
    "fifo": r"vehicle\.yaml: not a regular file: a FIFO",
    "dev_zero": r"vehicle\.yaml: not a regular file: a character device",
    "folder": r"not a regular file: a folder|neither a spec file",
    "symlink_loop": r"vehicle\.yaml: .*(symbolic links|symlink loop)",
    "huge_file": r"vehicle\.yaml: file too large: 67108864 bytes \(at most 8388608\)",
    "huge_name": r"vehicle\.yaml:2: vehicle\.name: String should have at most 64 characters "
    r"\(got 'n{200}\.\.\.' \(5,000,000",
}


@pytest.mark.parametrize("kind", SPECIAL, ids=SPECIAL.keys())
@pytest.mark.parametrize("command", ["validate", "build-dataset", "tree"])
def test_paths_that_are_not_spec_files(
    kind: str, command: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = _special_path(tmp_path / "in", kind) if (tmp_path / "in").mkdir() is None else None
    assert spec is not None
    started = time.monotonic()
    code, stdout, err = _run(_command_line(command, spec, tmp_path / "out"), capsys)
    _assert_one_error_line(code, stdout, err, SPECIAL[kind])
    assert not (tmp_path / "out").exists()
    assert time.monotonic() - started < HANG_BOUND_S
