"""The spec models: a valid spec loads with its defaults, the schema is generated and committed."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mmframework.errors import SpecError
from mmframework.spec import load_spec
from mmframework.spec.schema import schema_text

HERE = Path(__file__).parent
ROOT = HERE.parents[1]


def test_valid_spec_loads_with_thesis_defaults() -> None:
    spec = load_spec(HERE / "valid_base.yaml")
    assert spec.tags == ["go", "skip"]
    assert (spec.model.lora.r, spec.model.lora.alpha, spec.model.lora.dropout) == (8, 16, 0.1)
    assert spec.model.training.batch_size == 8
    assert spec.model.training.gradient_accumulation == 2
    assert spec.model.training.early_stopping_patience == 3
    assert spec.confidence.n_oc == 7 and spec.confidence.oc_temperature == 0.9
    assert spec.confidence.n_src == 5 and spec.confidence.src_temperature == 0.3
    assert spec.confidence.beta == 0.8 and spec.confidence.threshold == 50.0


def test_spec_objects_are_frozen() -> None:
    spec = load_spec(HERE / "valid_base.yaml")
    with pytest.raises(Exception, match="frozen"):
        spec.vehicle.name = "other"  # type: ignore[misc]


def test_committed_schema_is_current() -> None:
    committed = (ROOT / "schemas" / "vehicle.schema.json").read_text(encoding="utf-8")
    assert committed == schema_text(), "schemas/vehicle.schema.json is stale: run `make schemas`"


def test_schema_describes_every_property() -> None:
    schema = json.loads(schema_text())
    missing = []
    for name, definition in schema["$defs"].items():
        for prop, body in definition.get("properties", {}).items():
            if "description" not in body:
                missing.append(f"{name}.{prop}")
    assert missing == []


@pytest.mark.parametrize("vehicle", ["rami_poc", "zeno_ros"])
def test_bundled_specs_start_with_schema_comment(vehicle: str) -> None:
    path = ROOT / "plugins" / vehicle / "src" / vehicle / "vehicle.yaml"
    first = path.read_text(encoding="utf-8").splitlines()[0]
    assert first.startswith("# yaml-language-server: $schema=")
    target = (path.parent / first.split("$schema=", 1)[1]).resolve()
    assert target == (ROOT / "schemas" / "vehicle.schema.json").resolve()


def test_missing_file_is_a_spec_error(tmp_path: Path) -> None:
    with pytest.raises(SpecError, match="file not found"):
        load_spec(tmp_path / "nope.yaml")
