"""Duplicate keys, alias bombs and deep nesting in a spec's YAML: one error line, quickly."""

from __future__ import annotations

from pathlib import Path

import pytest

from mmframework.errors import SpecError
from mmframework.spec import load_spec
from mmframework.spec.positions import node_lines

BASE = Path(__file__).resolve().parents[1] / "spec" / "valid_base.yaml"

BILLION_LAUGHS = "\n".join(
    [
        'a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]',
        *(f"{c}: &{c} [{', '.join([f'*{p}'] * 9)}]" for p, c in zip("abcdefgh", "bcdefghi", strict=True)),
    ]
)


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "vehicle.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_a_second_name_is_an_error_with_both_lines(tmp_path: Path) -> None:
    text = BASE.read_text().replace("  name: demo\n", "  name: demo\n  name: renamed\n", 1)
    with pytest.raises(SpecError, match=r"vehicle\.yaml:3: duplicate key 'name' \(also on line 2\)"):
        load_spec(_write(tmp_path, text))


def test_a_second_subtree_is_an_error_with_both_lines(tmp_path: Path) -> None:
    second = "  go:\n    type: sequence\n    children:\n      - {type: behaviour, behaviour: core.fail}\n"
    text = BASE.read_text().replace("memory:\n", second + "memory:\n", 1)
    with pytest.raises(SpecError, match=r":15: duplicate key 'go' \(also on line 11\)"):
        load_spec(_write(tmp_path, text))


def test_merge_keys_may_repeat_and_be_overridden(tmp_path: Path) -> None:
    text = BASE.read_text().replace(
        "keyword_filters:\n", "x-defaults: &defaults {enabled: true}\nkeyword_filters:\n  <<: *defaults\n", 1
    )
    with pytest.raises(SpecError, match="unknown key 'x-defaults'"):  # the merge itself is fine
        load_spec(_write(tmp_path, text))


def test_billion_laughs_is_refused(tmp_path: Path) -> None:
    with pytest.raises(SpecError, match="aliases expand to more than"):
        load_spec(_write(tmp_path, BILLION_LAUGHS))


def test_a_recursive_alias_is_refused(tmp_path: Path) -> None:
    with pytest.raises(SpecError, match="recursive YAML alias"):
        load_spec(_write(tmp_path, "a: &a [1, *a]\n"))


@pytest.mark.parametrize("depth", [300, 100_000])
def test_deep_nesting_is_refused(tmp_path: Path, depth: int) -> None:
    with pytest.raises(SpecError, match="nest"):
        load_spec(_write(tmp_path, "a: " + "[" * depth + "]" * depth + "\n"))


def test_node_lines_walks_an_aliased_node_once() -> None:
    import yaml

    lines = node_lines(yaml.compose(BILLION_LAUGHS, Loader=yaml.SafeLoader))
    assert len(lines) < 200
    assert lines[("i",)] == 9
