"""Property: every byte string read as a test file gives cases or a DatasetError, never another exception."""

from __future__ import annotations

import json
import tempfile
from pathlib import Path
from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mmframework.dataset.testfile import Case, read_test_file
from mmframework.errors import MmfError
from mmframework.spec import load_spec

TOY_SPEC = Path(__file__).resolve().parents[1] / "confidence" / "toy_vehicle.yaml"
SPEC = load_spec(TOY_SPEC)
TAGS = ["find yellow buoy", "pass through", "catch ring", "surface", "skip", "teleport", ""]
KEYS = ["command", "expected", "memory", "prompt_type", "previous_response", "clarification", "failure", "repeat"]

json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=True) | st.text(max_size=20),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=10), inner, max_size=4),
    max_leaves=12,
)
# Cases close to valid ones reach the deeper checks (tags, memory fields, prompt kinds, failures).
near_cases = st.fixed_dictionaries(
    {},
    optional={
        "command": st.text(max_size=30) | json_values,
        "expected": st.lists(st.sampled_from(TAGS), max_size=4) | json_values,
        "memory": st.dictionaries(st.sampled_from(["buoys_found", "ring_caught", "nope"]), json_values, max_size=3)
        | json_values,
        "prompt_type": st.sampled_from(["classic", "clarification", "failure", "repeat", "self_reflection", "x"])
        | json_values,
        "previous_response": st.lists(st.sampled_from(TAGS), max_size=3) | json_values,
        "clarification": st.text(max_size=20) | json_values,
        "failure": st.fixed_dictionaries(
            {},
            optional={"task": st.sampled_from(TAGS) | json_values, "reason": json_values, "plan": json_values},
        )
        | json_values,
        "repeat": st.text(max_size=20) | json_values,
    },
)


def _line(value: Any) -> str:
    return json.dumps(value, allow_nan=True)


lines = st.one_of(
    near_cases.map(_line),
    json_values.map(_line),
    st.text(max_size=40),
    st.just(""),
)
files = st.one_of(
    st.lists(lines, max_size=5).map(lambda ls: "\n".join(ls).encode("utf-8", "surrogatepass")),
    st.binary(max_size=200),
)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=files)
def test_any_test_file_gives_cases_or_an_mmf_error(data: bytes) -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "cases.jsonl"
        path.write_bytes(data)
        try:
            cases = read_test_file(path, SPEC)
        except MmfError as exc:
            assert str(exc).startswith(str(path)), str(exc)  # every error names the file (and the line)
            return
    assert all(isinstance(c, Case) for c in cases)
    assert all(c.command and isinstance(c.command, str) for c in cases)
