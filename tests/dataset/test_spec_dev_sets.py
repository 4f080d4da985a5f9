"""Development sets a spec names under data.dev_sets: built from the writers' text beside it, read by name."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mmframework.dataset import read_test_file
from mmframework.dataset.devsets import dev_set_file, exam_set_file, spec_dev_sets, write_spec_dev_sets
from mmframework.errors import MmfError, SpecError
from mmframework.spec import load_spec

BASE = Path(__file__).resolve().parents[1] / "spec" / "valid_base.yaml"

# A second request group, so that a folder of '<group>.txt' files has an order to follow.
ANCHOR = """\
    anchor:
      train: [stay here]
      test: [hold your position]
"""


def _spec(folder: Path, dev_sets: str) -> Path:
    text = BASE.read_text(encoding="utf-8").replace("  plans:\n", ANCHOR + "  plans:\n")
    text += "    - {id: anchor, request: anchor, plan: [skip]}\n"
    spec = folder / "vehicle.yaml"
    spec.write_text(text + "data:\n  dev_sets:\n" + dev_sets, encoding="utf-8")
    return spec


def _writers(folder: Path) -> None:
    (folder / "dev" / "formal").mkdir(parents=True)
    (folder / "dev" / "formal" / "anchor.txt").write_text("remain where you are\nstay here\n")
    (folder / "dev" / "formal" / "go.txt").write_text("proceed over there\n\nremain where you are\n")
    (folder / "dev" / "ood").mkdir()
    (folder / "dev" / "ood" / "chitchat.txt").write_text("how are you\nproceed over there\n")


SETS = """\
    in_domain:
      file: dev/in_domain.jsonl
      sources: [dev/formal]
      seed: 3
    out_of_domain:
      file: dev/out_of_domain.jsonl
      sources: [dev/ood/chitchat.txt]
      request: anchor
      seed: 3
"""


def test_sets_are_built_in_spec_order_and_request_order_without_repeats(tmp_path: Path) -> None:
    _writers(tmp_path)
    spec = load_spec(_spec(tmp_path, SETS))
    built = spec_dev_sets(spec)
    assert list(built) == ["in_domain", "out_of_domain"]
    # The folder is read in the spec's request order (go, then anchor); 'stay here' is a train phrasing.
    assert [(c["command"], c["expected"]) for c in built["in_domain"].cases] == [
        ("proceed over there", ["go"]),
        ("remain where you are", ["go"]),
    ]
    assert built["in_domain"].dropped == ("remain where you are", "stay here")
    # An earlier set's command is never repeated.
    assert [c["command"] for c in built["out_of_domain"].cases] == ["how are you"]
    assert built["out_of_domain"].dropped == ("proceed over there",)


def test_written_sets_are_read_back_by_name(tmp_path: Path) -> None:
    _writers(tmp_path)
    spec = load_spec(_spec(tmp_path, SETS))
    write_spec_dev_sets(spec)
    cases = read_test_file(dev_set_file(spec, "out_of_domain"), spec)
    assert [(c.command, c.expected) for c in cases] == [("how are you", ("skip",))]
    assert dev_set_file(spec, "in_domain") == (tmp_path / "dev" / "in_domain.jsonl").resolve()


def test_a_set_kept_as_written_only_filters_later_sets(tmp_path: Path) -> None:
    _writers(tmp_path)
    (tmp_path / "dev" / "hard.jsonl").write_text(
        json.dumps({"command": "how are you", "expected": ["go"]}) + "\n", encoding="utf-8"
    )
    sets = "    hard:\n      file: dev/hard.jsonl\n    out_of_domain:\n" + SETS.split("    out_of_domain:\n")[1]
    spec = load_spec(_spec(tmp_path, sets))
    built = spec_dev_sets(spec)
    assert list(built) == ["out_of_domain"]
    assert [c["command"] for c in built["out_of_domain"].cases] == ["proceed over there"]
    assert built["out_of_domain"].dropped == ("how are you",)


def test_an_unknown_set_name_lists_the_known_ones(tmp_path: Path) -> None:
    _writers(tmp_path)
    spec = load_spec(_spec(tmp_path, SETS))
    with pytest.raises(MmfError, match=r"demo has no development set 'dev' \(known: in_domain, out_of_domain\)"):
        dev_set_file(spec, "dev")


@pytest.mark.parametrize(
    ("sets", "message"),
    [
        ("    hard: {file: dev/missing.jsonl}\n", r"data\.dev_sets\.hard\.file: development set file not found"),
        ("    x: {file: x.jsonl, sources: [dev/nowhere.txt]}\n", r"data\.dev_sets\.x\.sources\.0: not found"),
        ("    x: {file: ../x.jsonl, sources: [dev/formal]}\n", r"data\.dev_sets\.x\.file: .*resolves outside"),
        ("    x: {file: x.jsonl, sources: [/etc/hostname]}\n", r"data\.dev_sets\.x\.sources\.0: absolute path"),
        ("    x: {file: x.jsonl, sources: [dev/formal], request: nope}\n", r"data\.dev_sets\.x\.request: unknown"),
    ],
)
def test_bad_dev_set_entries_name_the_line_and_field(tmp_path: Path, sets: str, message: str) -> None:
    _writers(tmp_path)
    with pytest.raises(SpecError, match=rf"vehicle\.yaml:\d+: {message}"):
        load_spec(_spec(tmp_path, sets))


EXAM = """\
  exam_sets:
    exam:
      file: exam/exam.jsonl
      sources: [exam/chitchat.txt]
      request: anchor
      seed: 4
"""


def test_exam_sets_are_built_after_the_development_sets_and_never_repeat_them(tmp_path: Path) -> None:
    _writers(tmp_path)
    (tmp_path / "exam").mkdir()
    (tmp_path / "exam" / "chitchat.txt").write_text("how are you\nnice weather today\n")
    spec = load_spec(_spec(tmp_path, SETS + EXAM))
    built = write_spec_dev_sets(spec)
    assert list(built) == ["in_domain", "out_of_domain", "exam"]
    assert [c["command"] for c in built["exam"].cases] == ["nice weather today"]
    assert built["exam"].dropped == ("how are you",)
    cases = read_test_file(exam_set_file(spec, "exam"), spec)
    assert [(c.command, c.expected) for c in cases] == [("nice weather today", ("skip",))]
    # A development set's name never reaches an exam set, nor the reverse.
    with pytest.raises(MmfError, match=r"demo has no exam set 'in_domain' \(known: exam\)"):
        exam_set_file(spec, "in_domain")
    with pytest.raises(MmfError, match=r"demo has no development set 'exam'"):
        dev_set_file(spec, "exam")


def test_an_exam_set_may_not_share_a_development_set_name(tmp_path: Path) -> None:
    _writers(tmp_path)
    (tmp_path / "exam").mkdir()
    (tmp_path / "exam" / "chitchat.txt").write_text("nice weather today\n")
    with pytest.raises(SpecError, match=r"data\.exam_sets\.in_domain: exam set 'in_domain' has the name of a dev"):
        load_spec(_spec(tmp_path, SETS + EXAM.replace("    exam:\n", "    in_domain:\n")))
