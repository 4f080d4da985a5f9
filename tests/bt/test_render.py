"""ASCII and dot renderings; the ASCII form of every bundled subtree is a golden file.

Golden files live in ``tests/golden/trees/<vehicle>/<subtree>.txt``. The cases cover every vehicle the
plugin host registers and every subtree its spec declares, so a new vehicle's trees are covered as soon as
it is installed. ``UPDATE_GOLDEN=1 pytest tests/bt/test_render.py`` rewrites them.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import pytest

from mmframework.bt.builder import build_tree
from mmframework.bt.context import LeafContext
from mmframework.bt.render import render_ascii, render_dot
from mmframework.plugins import make_host

from .conftest import leaf, toy_spec

GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "trees"


def _bundled_subtrees() -> list[tuple[str, str]]:
    host = make_host()
    cases: list[tuple[str, str]] = []
    for vehicle in sorted(host.vehicles().items):
        spec = host.load_vehicle(vehicle)
        cases.extend((vehicle, name) for name in spec.behavior_trees)
    return cases


@pytest.mark.parametrize(("vehicle", "subtree"), _bundled_subtrees())
def test_golden_ascii_tree(vehicle: str, subtree: str, plugin_host: Any) -> None:
    spec = plugin_host.load_vehicle(vehicle)
    # Every leaf must resolve to a registered behaviour: a golden file of a tree that cannot be built is a lie.
    build_tree(spec, subtree, plugin_host, LeafContext(memory_defaults={f.name: f.default for f in spec.memory}))
    text = render_ascii(spec, subtree)
    path = GOLDEN / vehicle / f"{subtree}.txt"
    if os.environ.get("UPDATE_GOLDEN") == "1":
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    assert path.is_file(), f"no golden file {path}; run UPDATE_GOLDEN=1 pytest tests/bt/test_render.py"
    assert text == path.read_text(encoding="utf-8")


def test_no_stale_golden_files() -> None:
    expected = {GOLDEN / v / f"{s}.txt" for v, s in _bundled_subtrees()}
    vehicles = {v for v, _ in _bundled_subtrees()}
    found = {p for p in GOLDEN.glob("*/*.txt") if p.parent.name in vehicles}
    assert found <= expected, f"golden files of removed subtrees: {sorted(map(str, found - expected))}"


TOY = {
    "root": {
        "type": "selector",
        "children": [
            {
                "type": "sequence",
                "memory": False,
                "name": "fast way",
                "children": [
                    leaf("core.check_memory", field="flag"),
                    {"type": "timeout", "duration": 30, "child": leaf("core.wait", ticks=3)},
                ],
            },
            {
                "type": "parallel",
                "policy": "success_on_one",
                "children": [
                    {"type": "retry", "attempts": 2, "name": "try twice", "child": leaf("core.succeed")},
                    {"type": "subtree", "subtree": "shared"},
                ],
            },
        ],
    },
    "shared": {"type": "inverter", "child": leaf("core.fail", name='say "no"', message="no")},
}


def test_ascii_symbols_and_details() -> None:
    assert render_ascii(toy_spec(TOY), "root") == (
        "[o] root\n"
        "    {-} fast way\n"
        "        --> check memory (core.check_memory field='flag')\n"
        "        -^- timeout, 30 s mission time\n"
        "            --> wait (core.wait ticks=3)\n"
        "    /_/ parallel (success_on_one)\n"
        "        -^- try twice (retry, 2 attempts)\n"
        "            --> succeed (core.succeed)\n"
        "        -^- shared (inverter)  [subtree shared]\n"
        "            --> say \"no\" (core.fail message='no')\n"
    )


def test_dot_text_is_plain_graphviz() -> None:
    text = render_dot(toy_spec(TOY), ["root", "shared"])
    assert text.startswith('digraph "toy" {\n  rankdir=TB;\n')
    assert text.endswith("}\n")
    assert 'label="? root"' in text and 'label="⇉ parallel"' in text
    assert 'shape=hexagon, label="◊ try twice\\nretry, 2 attempts"' in text
    assert 'label="say \\"no\\"\\ncore.fail"' in text
    assert text.count("shape=") == 10 + 2  # both roots drawn: the shared subtree inlined and on its own
    assert text.count(" -> ") == 9 + 1
