"""`mmf tree VEHICLE [TAG] [--dot FILE]`."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from mmframework.cli import main
from mmframework.testing.components import missing_component

GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "trees"


def test_tree_prints_every_subtree(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tree", "rami_poc"]) == 0
    out = capsys.readouterr().out
    assert "# pass_through (runs: pass through)\n" in out
    assert "# at_damaged_pipe (no operation runs it directly)\n" in out
    assert (GOLDEN / "rami_poc" / "pass_through.txt").read_text(encoding="utf-8") in out


@pytest.mark.parametrize("target", ["pass through", "pass_through"])
def test_tree_by_tag_or_subtree(target: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tree", "rami_poc", target]) == 0
    out = capsys.readouterr().out
    assert out == "# pass_through (runs: pass through)\n" + (GOLDEN / "rami_poc" / "pass_through.txt").read_text(
        encoding="utf-8"
    )


def test_tree_refuses_skip_and_unknown_tags(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tree", "rami_poc", "skip"]) == 1
    assert "operation 'skip' has no subtree" in capsys.readouterr().err
    assert main(["tree", "rami_poc", "fly"]) == 1
    assert "'fly' is neither an operation tag nor a subtree of rami_poc (known: acquire target," in (
        capsys.readouterr().err
    )


def test_tree_writes_dot(tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:
    # Without graphviz the dot text is still written, and one line says why there is no PNG.
    monkeypatch.setattr(shutil, "which", lambda name: None)
    dot = tmp_path / "out" / "catch_ring.dot"
    assert main(["tree", "rami_poc", "catch ring", "--dot", str(dot)]) == 0
    out = capsys.readouterr().out
    assert f"wrote {dot} (graphviz 'dot' not found: no PNG; install graphviz to render it)" in out
    text = dot.read_text(encoding="utf-8")
    assert text.startswith('digraph "rami_poc" {') and 'label="pull ring\\nrami.pull_ring"' in text
    assert not dot.with_suffix(".png").exists()


def test_tree_renders_png_with_graphviz(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    if shutil.which("dot") is None:
        missing_component("graphviz is not installed", install="make setup-graphviz installs it")
    dot = tmp_path / "all.dot"
    assert main(["tree", "rami_poc", "--dot", str(dot)]) == 0
    assert dot.with_suffix(".png").stat().st_size > 0
