"""Data files beside a spec: merged into its dataset section, guarded like the spec, errors located in them."""

from __future__ import annotations

import json
import os
import textwrap
from pathlib import Path

import pytest
import yaml

from mmframework.errors import SpecError
from mmframework.plugins import make_host
from mmframework.spec import load_spec
from mmframework.spec.loader import one_file_data
from mmframework.spec.schema import dataset_file_schema_text
from mmframework.spec.yaml_guard import MAX_SPEC_BYTES
from mmframework.store import spec_hash

HERE = Path(__file__).parent
BASE = HERE / "valid_base.yaml"

DOMAIN = """\
vehicle:
  name: demo
  description: A demo vehicle.
operations:
  - tag: go
    description: goes there
    subtree: go
  - tag: skip
    description: does nothing
behavior_trees:
  go:
    type: sequence
    children:
      - {type: behaviour, behaviour: core.succeed}
memory:
  - name: done
    type: bool
    default: false
    render: "{{ 'Done' if value else 'Not done' }}"
  - name: count
    type: int
    default: 0
    minimum: 0
    maximum: 2
    render: "{{ value }} of 2"
keyword_filters:
  fields:
    done: [go, done]
dataset:
  examples_per_batch: 10
"""

REQUESTS = """\
# The request groups.
requests:
  go:
    train: [go there, move there]
    test: [please go over there]
"""

PLANS = """\
plans:
  - id: go
    request: go
    plan: [go]
"""


def _split_spec(folder: Path, *, data: str = "data:\n  dataset: [data/requests.yaml, data/plans.yaml]\n") -> Path:
    (folder / "data").mkdir(parents=True, exist_ok=True)
    (folder / "data" / "requests.yaml").write_text(REQUESTS, encoding="utf-8")
    (folder / "data" / "plans.yaml").write_text(PLANS, encoding="utf-8")
    spec = folder / "vehicle.yaml"
    spec.write_text(DOMAIN + data, encoding="utf-8")
    return spec


def test_a_split_spec_parses_to_the_one_file_spec(tmp_path: Path) -> None:
    split = load_spec(_split_spec(tmp_path))
    whole = load_spec(BASE)
    assert split.dataset == whole.dataset
    assert split.data.dataset == ["data/requests.yaml", "data/plans.yaml"]
    assert spec_hash(split) == spec_hash(whole)


def test_a_one_file_spec_has_no_data_files() -> None:
    spec = load_spec(BASE)
    assert spec.data.dataset == [] and spec.data.dev_sets == {}


def test_lists_are_joined_and_mappings_merged_across_files(tmp_path: Path) -> None:
    spec_path = _split_spec(tmp_path, data="data:\n  dataset: [data/requests.yaml, data/plans.yaml, data/more.yaml]\n")
    (tmp_path / "data" / "more.yaml").write_text(
        "requests:\n  stay:\n    train: [stay here]\n    test: [hold position]\n"
        "plans:\n  - {id: stay, request: stay, plan: [skip]}\n",
        encoding="utf-8",
    )
    spec = load_spec(spec_path)
    assert list(spec.dataset.requests) == ["go", "stay"]
    assert [p.id for p in spec.dataset.plans] == ["go", "stay"]


def test_a_validation_error_in_a_data_file_names_that_file_and_line(tmp_path: Path) -> None:
    spec_path = _split_spec(tmp_path)
    (tmp_path / "data" / "plans.yaml").write_text(PLANS + "  - id: bad\n    request: go\n    plan: []\n")
    with pytest.raises(SpecError, match=r"data/plans\.yaml:7: dataset\.plans\.1\.plan: .*at least 1 item"):
        load_spec(spec_path)


def test_a_cross_reference_error_in_a_later_file_counts_its_list_items_after_the_earlier_ones(tmp_path: Path) -> None:
    spec_path = _split_spec(tmp_path, data="data:\n  dataset: [data/requests.yaml, data/plans.yaml, data/more.yaml]\n")
    (tmp_path / "data" / "more.yaml").write_text(
        "# more batches\nplans:\n  - id: two\n    request: nowhere\n    plan: [go]\n", encoding="utf-8"
    )
    with pytest.raises(SpecError, match=r"data/more\.yaml:\d: dataset\.plans\.1\.request: .*nowhere"):
        load_spec(spec_path)


def test_a_yaml_error_in_a_data_file_names_that_file_and_line(tmp_path: Path) -> None:
    spec_path = _split_spec(tmp_path)
    (tmp_path / "data" / "requests.yaml").write_text("requests:\n  go: [unclosed\n")
    with pytest.raises(SpecError, match=r"data/requests\.yaml:\d+: YAML syntax error"):
        load_spec(spec_path)


def test_an_unknown_key_in_a_data_file_names_that_file(tmp_path: Path) -> None:
    spec_path = _split_spec(tmp_path)
    (tmp_path / "data" / "plans.yaml").write_text(PLANS + "plan:\n  - id: typo\n")
    with pytest.raises(SpecError, match=r"data/plans\.yaml:5: dataset\.plan: unknown key 'plan'"):
        load_spec(spec_path)


def test_a_key_in_both_the_spec_and_a_data_file_is_refused(tmp_path: Path) -> None:
    spec_path = _split_spec(tmp_path)
    (tmp_path / "data" / "plans.yaml").write_text(PLANS + "examples_per_batch: 20\n")
    with pytest.raises(SpecError, match=r"data/plans\.yaml:5: dataset\.examples_per_batch: .*given twice \(also at "):
        load_spec(spec_path)


def test_a_request_group_in_two_files_is_refused_naming_both(tmp_path: Path) -> None:
    spec_path = _split_spec(tmp_path, data="data:\n  dataset: [data/requests.yaml, data/plans.yaml, data/again.yaml]\n")
    (tmp_path / "data" / "again.yaml").write_text("requests:\n  go:\n    train: [x]\n    test: [y]\n")
    with pytest.raises(SpecError, match=r"data/again\.yaml:2: dataset\.requests\.go: .*also at .*requests\.yaml:3"):
        load_spec(spec_path)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("requests:\n  go: {train: [a], test: [b]}\n  go: {train: [c], test: [d]}\n", r"duplicate key 'go'"),
        ("- a list\n", r"a dataset file must be a mapping of dataset keys, got list"),
        ("requests: &r [*r]\n", r"recursive YAML alias"),
        ("requests: !!python/name:os.system\n", r"tag refused"),
    ],
)
def test_the_spec_guards_apply_to_data_files(tmp_path: Path, content: str, message: str) -> None:
    spec_path = _split_spec(tmp_path)
    (tmp_path / "data" / "requests.yaml").write_text(content)
    with pytest.raises(SpecError, match=rf"data/requests\.yaml:\d+: .*{message}"):
        load_spec(spec_path)


def test_an_alias_bomb_in_a_data_file_is_refused(tmp_path: Path) -> None:
    spec_path = _split_spec(tmp_path)
    bomb = ["a: &a [x, x, x, x, x, x, x, x, x]"]
    bomb += [f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join([f'*{chr(97 + i)}'] * 9)}]" for i in range(8)]
    (tmp_path / "data" / "requests.yaml").write_text("\n".join(bomb) + "\n")
    with pytest.raises(SpecError, match=r"data/requests\.yaml:\d+: YAML aliases expand to more than"):
        load_spec(spec_path)


def test_a_data_file_over_the_size_limit_is_refused(tmp_path: Path) -> None:
    spec_path = _split_spec(tmp_path)
    with (tmp_path / "data" / "requests.yaml").open("w") as handle:
        handle.truncate(MAX_SPEC_BYTES + 1)
    with pytest.raises(SpecError, match=r"data/requests\.yaml: file too large"):
        load_spec(spec_path)


@pytest.mark.parametrize("named", ["/etc/passwd", "../outside.yaml", "data/../../outside.yaml"])
def test_data_files_outside_the_spec_folder_are_refused(tmp_path: Path, named: str) -> None:
    (tmp_path / "outside.yaml").write_text(REQUESTS)
    spec_path = _split_spec(tmp_path / "vehicle", data=f"data:\n  dataset: [data/plans.yaml, {named!r}]\n")
    with pytest.raises(SpecError, match=r"vehicle\.yaml:\d+: data\.dataset\.1: .*(absolute path|outside)"):
        load_spec(spec_path)


def test_a_symlink_out_of_the_folder_is_refused(tmp_path: Path) -> None:
    (tmp_path / "outside.yaml").write_text(REQUESTS)
    spec_path = _split_spec(tmp_path / "vehicle")
    (tmp_path / "vehicle" / "data" / "requests.yaml").unlink()
    (tmp_path / "vehicle" / "data" / "requests.yaml").symlink_to(tmp_path / "outside.yaml")
    with pytest.raises(SpecError, match="resolves outside"):
        load_spec(spec_path)


def test_a_missing_data_file_is_named(tmp_path: Path) -> None:
    spec_path = _split_spec(tmp_path)
    (tmp_path / "data" / "plans.yaml").unlink()
    with pytest.raises(SpecError, match=r"data/plans\.yaml: file not found"):
        load_spec(spec_path)


@pytest.mark.parametrize("value", ["data/requests.yaml", "[1, 2]", "{a: b}"])
def test_data_dataset_must_be_a_list_of_names(tmp_path: Path, value: str) -> None:
    spec_path = _split_spec(tmp_path, data=f"data:\n  dataset: {value}\n")
    with pytest.raises(SpecError, match=r"vehicle\.yaml:\d+: data\.dataset: must be a list of file names"):
        load_spec(spec_path)


def test_editing_a_data_file_reloads_the_spec(tmp_path: Path) -> None:
    spec_path = _split_spec(tmp_path)
    assert load_spec(spec_path).dataset.requests["go"].train == ["go there", "move there"]
    requests = tmp_path / "data" / "requests.yaml"
    requests.write_text(REQUESTS.replace("move there", "head there now"))
    os.utime(requests, ns=(1, 1))  # a different stamp even on a coarse clock
    assert load_spec(spec_path).dataset.requests["go"].train == ["go there", "head there now"]


def test_a_plugin_name_error_in_a_data_file_names_that_file(tmp_path: Path) -> None:
    spec_path = _split_spec(tmp_path)
    (tmp_path / "data" / "plans.yaml").write_text(
        textwrap.dedent("""\
            plans:
              - id: go
                request: go
                plan: [go, no_such_tag]
        """)
    )
    with pytest.raises(SpecError, match=r"data/plans\.yaml:4: dataset\.plans\.0\.plan"):
        make_host(entry_points=False).load_vehicle(str(spec_path))


@pytest.mark.parametrize("vehicle", ["rami_poc", "zeno_ros"])
def test_bundled_specs_keep_the_domain_and_name_their_data_files(vehicle: str) -> None:
    spec = make_host().load_vehicle(vehicle)
    assert spec.data.dataset == ["data/requests.yaml", "data/plans.yaml", "data/phrasings.yaml"]
    path = make_host().spec_path(vehicle)
    raw = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    assert "requests" not in raw["dataset"] and "plans" not in raw["dataset"]


def test_committed_dataset_file_schema_is_current() -> None:
    committed = (HERE.parents[1] / "schemas" / "dataset-file.schema.json").read_text(encoding="utf-8")
    assert committed == dataset_file_schema_text(), "schemas/dataset-file.schema.json is stale: run `make schemas`"
    schema = json.loads(committed)
    assert "required" not in schema and {"requests", "plans", "mirrors"} <= set(schema["properties"])


@pytest.mark.parametrize("vehicle", ["rami_poc", "zeno_ros"])
@pytest.mark.parametrize("name", ["requests.yaml", "plans.yaml"])
def test_bundled_data_files_start_with_their_schema_comment(vehicle: str, name: str) -> None:
    path = HERE.parents[1] / "plugins" / vehicle / "src" / vehicle / "data" / name
    first = path.read_text(encoding="utf-8").splitlines()[0]
    assert first.startswith("# yaml-language-server: $schema=")
    target = (path.parent / first.split("$schema=", 1)[1]).resolve()
    assert target == (HERE.parents[1] / "schemas" / "dataset-file.schema.json").resolve()


def test_mmf_schema_writes_the_dataset_file_schema_beside_the_spec_schema(tmp_path: Path) -> None:
    from mmframework.cli import main

    assert main(["schema", "--out", str(tmp_path / "vehicle.schema.json")]) == 0
    assert (tmp_path / "dataset-file.schema.json").read_text(encoding="utf-8") == dataset_file_schema_text()
    assert main(["schema", "--check", "--out", str(tmp_path / "vehicle.schema.json")]) == 0
    (tmp_path / "dataset-file.schema.json").write_text("{}")
    assert main(["schema", "--check", "--out", str(tmp_path / "vehicle.schema.json")]) == 1


@pytest.mark.parametrize("vehicle", ["rami_poc", "zeno_ros"])
def test_bundled_specs_hash_and_build_as_their_one_file_form(vehicle: str, tmp_path: Path) -> None:
    """Moving keys into data files keeps the spec hash and the dataset, so trained models stay found."""
    from mmframework.dataset.builder import build_dataset, dataset_hash

    host = make_host()
    split = host.load_vehicle(vehicle)
    one_file = tmp_path / "vehicle.yaml"
    data = one_file_data(Path(host.spec_path(vehicle)))
    data["confidence"].pop("novelty_limit")  # fitted on the development sets, which a one-file spec names none of
    one_file.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    whole = load_spec(one_file)
    assert whole.data.dataset == [] and whole.dataset == split.dataset
    assert spec_hash(whole) == spec_hash(split)
    assert dataset_hash(build_dataset(host.vehicle_for(whole))) == dataset_hash(build_dataset(host.vehicle_for(split)))
