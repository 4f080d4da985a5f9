"""Property: whatever text a spec file holds, loading it gives a valid spec or an MmfError, never anything else.

Three sources of inputs: random YAML-ish text, text mutations of the bundled specs (a line deleted,
duplicated or changed), and structural mutations (one value anywhere in a bundled spec replaced by a
random value: huge ints, bools, NaN, long strings, nested lists and mappings).
"""

from __future__ import annotations

import itertools
import tempfile
from pathlib import Path
from typing import Any

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mmframework.errors import MmfError
from mmframework.plugins import make_host
from mmframework.spec import VehicleSpec
from mmframework.spec.loader import one_file_data

ROOT = Path(__file__).resolve().parents[2]
SEEDS = {
    "valid_base": ROOT / "tests" / "spec" / "valid_base.yaml",
    "rami_poc": ROOT / "plugins" / "rami_poc" / "src" / "rami_poc" / "vehicle.yaml",
    "hull_inspector": ROOT / "examples" / "hull_inspector" / "src" / "hull_inspector" / "vehicle.yaml",
}
# The seeds are loaded beside no data files: each is its one-file form (dataset files merged in).
TEXTS = {name: yaml.safe_dump(one_file_data(path), sort_keys=False, allow_unicode=True) for name, path in SEEDS.items()}
DATA = {name: yaml.safe_load(text) for name, text in TEXTS.items()}
HOST = make_host(entry_points=True)
FUZZ = settings(
    max_examples=60, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True
)
_names = itertools.count()


def _load(text: str, folder: Path) -> VehicleSpec | None:
    """Load ``text`` as a spec beside the seed files' names; the MmfError cases return None."""
    # A fresh name each time: load_spec caches by path, modification time and size.
    path = folder / f"vehicle_{next(_names)}.yaml"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    try:
        spec = HOST.load_vehicle(str(path))
    except MmfError:
        return None
    return spec


# Pieces of YAML (keys of the spec, indentation, flow and block syntax, anchors), joined at random.
YAMLISH = st.lists(
    st.sampled_from(
        [
            *"abc_:- \n\t[]{},&*!|>'\"#%@`?.019",
            "\n  ",
            ": ",
            "- ",
            "vehicle",
            "name",
            "operations",
            "tag",
            "dataset",
            "plans",
            "requests",
            "&a ",
            "*a",
            "!!python/name:os.system",
            "<<: ",
            "{{ x }}",
            "demo",
        ]
    ),
    max_size=120,
).map("".join)
SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(10**12), max_value=10**12),
    st.sampled_from([0, -1, 10**9, 10**18, 2**64]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=30),
    st.sampled_from(["{{ 'a' * 10000000000 }}", "{{ undefined_name }}", "{% for", "../../etc/passwd", "/etc/passwd"]),
    st.text(alphabet="x", min_size=300, max_size=2000),
)
VALUES = st.recursive(
    SCALARS,
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner, max_size=4),
    max_leaves=8,
)


@FUZZ
@given(text=YAMLISH)
def test_random_yamlish_text(text: str) -> None:
    with tempfile.TemporaryDirectory() as folder:
        _load(text, Path(folder))


@FUZZ
@given(
    seed=st.sampled_from(sorted(TEXTS)),
    data=st.data(),
)
def test_line_mutations_of_the_bundled_specs(seed: str, data: st.DataObject) -> None:
    lines = TEXTS[seed].splitlines()
    for _ in range(data.draw(st.integers(min_value=1, max_value=3))):
        i = data.draw(st.integers(min_value=0, max_value=len(lines) - 1))
        action = data.draw(st.sampled_from(["delete", "duplicate", "replace", "insert", "indent"]))
        if action == "delete":
            del lines[i]
        elif action == "duplicate":
            lines.insert(i, lines[i])
        elif action == "replace":
            lines[i] = data.draw(YAMLISH)
        elif action == "insert":
            lines.insert(i, data.draw(YAMLISH))
        else:
            lines[i] = "  " + lines[i]
        if not lines:
            break
    with tempfile.TemporaryDirectory() as folder:
        _load("\n".join(lines) + "\n", Path(folder))


def _paths(node: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    found = [prefix] if prefix else []
    if isinstance(node, dict):
        for key, value in node.items():
            found += _paths(value, (*prefix, key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            found += _paths(value, (*prefix, i))
    return found


PATHS = {name: _paths(data) for name, data in DATA.items()}


@FUZZ
@given(seed=st.sampled_from(sorted(DATA)), data=st.data())
def test_value_mutations_of_the_bundled_specs(seed: str, data: st.DataObject) -> None:
    spec = yaml.safe_load(TEXTS[seed])  # a fresh copy
    path = data.draw(st.sampled_from(PATHS[seed]))
    parent = spec
    for key in path[:-1]:
        parent = parent[key]
    parent[path[-1]] = data.draw(VALUES)
    text = yaml.safe_dump(spec, allow_unicode=True)
    with tempfile.TemporaryDirectory() as folder:
        loaded = _load(text, Path(folder))
    if loaded is not None:
        # A mutation that still loads gives a spec whose values survive a round trip.
        assert VehicleSpec.model_validate(loaded.model_dump()) == loaded
