"""Every behavior tree of a freshly scaffolded vehicle builds: the scaffold's spec must match the leaves."""

from __future__ import annotations

from pathlib import Path

import pytest

from mmframework.cli import main


def test_scaffolded_trees_build(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["new-vehicle", "reef_probe", "--dir", str(tmp_path)]) == 0
    capsys.readouterr()
    assert main(["--plugins-dir", str(tmp_path), "tree", "reef_probe"]) == 0, capsys.readouterr().err
    out = capsys.readouterr().out
    assert "# hold_position (runs: hold position)" in out
    assert "# report_status (runs: report status)" in out
