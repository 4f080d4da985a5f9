"""Writers' training phrasings: read from their folders, filtered against what is held out, merged by the spec."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mmframework.dataset import build_dataset
from mmframework.dataset.phrasings import build_phrasings, deciding_fields, write_phrasings
from mmframework.errors import DatasetError, SpecError
from mmframework.spec import load_spec
from mmframework.spec.mirrors import training_variations

SPEC = """\
vehicle: {name: demo, description: A demo vehicle.}
operations:
  - {tag: go, description: goes there, subtree: go}
  - {tag: check, description: checks the result}
  - {tag: skip, description: does nothing}
behavior_trees:
  go: {type: behaviour, behaviour: core.succeed}
memory:
  - {name: done, type: bool, default: false, render: "{{ 'Done' if value else 'Not done' }}"}
keyword_filters:
  fields:
    done: [target]
dataset:
  examples_per_batch: 10
  requests:
    go:
      train: [go to the target, move to the target]
      test: [please head over to the target now]
    out_of_domain:
      train: [tell me a joke]
      test: [what is the time]
  plans:
    - {id: go, request: go, plan: [go], memory: [{done: false}]}
    - {id: check, request: go, plan: [check], memory: [{done: true}]}
    - {id: skip, request: out_of_domain, plan: [skip]}
data:
  dataset: [phrasings.yaml]
  dev_sets:
    dev: {file: dev.jsonl}
  phrasings:
    file: phrasings.yaml
    sources: [writers/terse, writers/chatty]
"""


def _vehicle(folder: Path) -> Path:
    (folder / "writers" / "terse" / "ood").mkdir(parents=True)
    (folder / "writers" / "chatty").mkdir(parents=True)
    (folder / "writers" / "terse" / "go.txt").write_text(
        "target, go\ngo to the target\nget over there\ndrive to the target\n"
    )
    (folder / "writers" / "terse" / "ood" / "chatter.txt").write_text("lol\nwhat is the time\nhello there\n")
    (folder / "writers" / "chatty" / "go.txt").write_text(
        "so yeah, drive to the target\nplease head on over to the target now\nwell, swim on to the target then\n"
    )
    (folder / "dev.jsonl").write_text(json.dumps({"command": "hello there", "expected": ["skip"]}) + "\n")
    (folder / "phrasings.yaml").write_text("phrasings: {}\n")
    spec = folder / "vehicle.yaml"
    spec.write_text(SPEC, encoding="utf-8")
    return spec


def test_the_filter_drops_what_is_held_out_repeated_near_or_without_its_keywords(tmp_path: Path) -> None:
    spec = load_spec(_vehicle(tmp_path))
    built = build_phrasings(spec)
    assert built.kept == {
        "go": ("target, go", "drive to the target", "so yeah, drive to the target", "well, swim on to the target then"),
        "out_of_domain": ("lol",),
    }
    reasons = {(d.label, d.command): d.reason for d in built.dropped}
    assert reasons == {
        ("terse/go", "go to the target"): "equals a train variation",
        ("terse/go", "get over there"): "names no keyword of done",  # its prompt could not tell go from check
        ("terse/ood/chatter", "what is the time"): "equals a held-out command",  # a test variation
        ("terse/ood/chatter", "hello there"): "equals a held-out command",  # a development command
        ("chatty/go", "please head on over to the target now"): (
            "near the held-out command 'please head over to the target now'"
        ),
    }
    assert deciding_fields(spec, "go") == {"done"} and deciding_fields(spec, "out_of_domain") == set()


def test_written_phrasings_join_the_train_variations_and_train(tmp_path: Path) -> None:
    path = _vehicle(tmp_path)
    spec = load_spec(path)
    write_phrasings(spec, build_phrasings(spec))
    spec = load_spec(path)
    assert training_variations(spec)["go"][:3] == ("go to the target", "move to the target", "target, go")
    assert "lol" in training_variations(spec)["out_of_domain"]
    commands = {r.command for r in build_dataset(spec).train}
    assert "well, swim on to the target then" in commands or "so yeah, drive to the target" in commands
    # Rebuilding from the spec that holds them gives the same file: its own phrasings are not the writers'.
    before = (tmp_path / "phrasings.yaml").read_text()
    write_phrasings(spec, build_phrasings(spec))
    assert (tmp_path / "phrasings.yaml").read_text() == before


def test_unknown_groups_and_bad_sources_are_one_line_errors(tmp_path: Path) -> None:
    path = _vehicle(tmp_path)
    (tmp_path / "writers" / "terse" / "og.txt").write_text("go on\n")
    with pytest.raises(DatasetError, match=r"terse: og\.txt names no request group of demo"):
        build_phrasings(load_spec(path))
    path.write_text(SPEC.replace("writers/chatty]", "writers/nowhere]"))
    with pytest.raises(SpecError, match=r"data\.phrasings\.sources\.1: not a folder: writers/nowhere"):
        load_spec(path)
    (tmp_path / "phrasings.yaml").write_text("phrasings:\n  og: [go on]\n")
    path.write_text(SPEC)
    with pytest.raises(SpecError, match=r"dataset\.phrasings\.og: unknown request group 'og'"):
        load_spec(path)


def test_a_recipe_may_keep_only_some_groups_phrasings(tmp_path: Path) -> None:
    path = _vehicle(tmp_path)
    path.write_text(
        SPEC.replace(
            "    sources: [writers/terse, writers/chatty]\n",
            "    sources: [writers/terse, writers/chatty]\n    requests: [out_of_domain]\n",
        )
    )
    built = build_phrasings(load_spec(path))
    assert built.kept == {"out_of_domain": ("lol",)}
    path.write_text(
        SPEC.replace(
            "    sources: [writers/terse, writers/chatty]\n",
            "    sources: [writers/terse, writers/chatty]\n    requests: [og]\n",
        )
    )
    with pytest.raises(SpecError, match=r"data\.phrasings\.requests\.0: unknown request group 'og'"):
        load_spec(path)
