"""Every `mmf` command of docs/porting-guide.md exists with the options it uses; the fast ones really run.

The slow ones (train, evaluate, calibrate, run, suggest-examples) run with the same arguments, on the same example, in
tests/examples/test_hull_inspector_end_to_end.py.
"""

from __future__ import annotations

import re
import shlex
import shutil
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import typer

from mmframework.cli import main
from mmframework.cli.app import app

ROOT = Path(__file__).resolve().parents[2]
GUIDE = ROOT / "docs" / "porting-guide.md"
FAST = {"new-vehicle", "validate", "tree", "send", "build-dataset"}
SLOW = {"train", "evaluate", "run", "suggest-examples", "calibrate"}


def guide_commands() -> list[list[str]]:
    blocks = re.findall(r"```sh\n(.*?)```", GUIDE.read_text(encoding="utf-8"), flags=re.DOTALL)
    return [shlex.split(line) for block in blocks for line in block.splitlines() if line.startswith("mmf ")]


def split(argv: list[str]) -> tuple[list[str], str, list[str]]:
    """(global options, command name, command arguments) of an `mmf ...` line."""
    args = argv[1:]
    global_opts = []
    while args[0].startswith("--"):
        global_opts += args[:2]
        args = args[2:]
    return global_opts, args[0], args[1:]


def click_command(name: str) -> Any:
    group = typer.main.get_command(app)  # typer's vendored click: a Group, read by duck typing
    command = group.commands.get(name)  # type: ignore[attr-defined]
    assert command is not None, f"the guide uses `mmf {name}`, which does not exist"
    return command


def test_the_guide_covers_the_whole_path() -> None:
    used = {split(c)[1] for c in guide_commands()}
    assert used == FAST | SLOW


@pytest.mark.parametrize("argv", guide_commands(), ids=lambda a: " ".join(a[3:6]))
def test_every_option_exists(argv: list[str]) -> None:
    _, name, args = split(argv)
    known = {opt for p in click_command(name).params for opt in (*p.opts, *p.secondary_opts)}
    used = [a for a in args if a.startswith("--")]
    assert set(used) <= known, f"mmf {name}: unknown options {sorted(set(used) - known)}"


@pytest.fixture
def own_hull_modules() -> Iterator[None]:
    """Put ``hull_inspector*`` in ``sys.modules`` back as it was: this test loads copies from a temporary folder."""
    before = {m: sys.modules[m] for m in sys.modules if m.split(".")[0] == "hull_inspector"}
    yield
    for module in [m for m in sys.modules if m.split(".")[0] == "hull_inspector"]:
        del sys.modules[module]
    sys.modules.update(before)


@pytest.mark.usefixtures("own_hull_modules")
def test_the_fast_commands_run(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """In a copy of the tree's examples folder, with the example replaced by a fresh scaffold where the guide
    makes one, exactly as a reader would type them."""
    monkeypatch.chdir(tmp_path)
    shutil.copytree(ROOT / "examples", tmp_path / "committed")
    for argv in guide_commands():
        global_opts, name, args = split(argv)
        if name not in FAST:
            continue
        if name == "new-vehicle":
            code = main([name, *args])
            assert code == 0, capsys.readouterr().err
            assert main(["--plugins-dir", "examples", "validate", "hull_inspector"]) == 0
            shutil.rmtree(tmp_path / "examples")
            shutil.copytree(tmp_path / "committed", tmp_path / "examples")  # go on with the finished port
            # The scaffold's submodules (hull_inspector.behaviours, ...) must not shadow the port's in this process.
            for module in [m for m in sys.modules if m.split(".")[0] == "hull_inspector"]:
                del sys.modules[module]
            continue
        code = main([*global_opts, name, *args])
        out, err = capsys.readouterr()
        if argv[-1] == "transect hull" and name == "send":
            assert code == 1 and "vehicle is docked, dive first" in out  # the guide says it fails
        else:
            assert code == 0, f"{' '.join(argv)}: {err}"
    assert (tmp_path / "datasets" / "hull_inspector" / "stats.json").is_file()
