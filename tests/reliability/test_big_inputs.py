"""Big inputs to `mmf evaluate`: too many lines are refused up front; the rest run behind progress bars, embedding
each distinct command once, and `--no-confidence` measures no novelty the decision does not need.

The timings (first output, refusal time) and the peak RSS of the issue's 10^6-line file are figures, measured by
benchmarks/big_test_file.py (docs/benchmarks.md); these tests check the behaviour.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mmframework.confidence.novelty import NoveltyIndex, embed_commands
from mmframework.dataset.testfile import Case
from mmframework.evaluation.runner import evaluate_items, items_from_cases
from mmframework.fileio import MAX_TEST_LINES
from mmframework.plugins import PluginHost
from mmframework.spec import load_spec
from mmframework.testing.lookup import LookupPlanner

from .conftest import TOY_SPEC, assert_one_error_line, run_cli

CASES = [
    {"command": "cross the gate", "memory": {"buoys_found": 2}, "expected": ["pass through"]},
    {"command": "grab the ring", "memory": {"ring_caught": False}, "expected": ["catch ring"]},
    {"command": "go up to the surface", "expected": ["surface"]},
]


def _write(path: Path, lines: int) -> Path:
    with path.open("w", encoding="utf-8") as out:
        for i in range(lines):
            out.write(json.dumps(CASES[i % len(CASES)]) + "\n")
    return path


def test_a_file_of_a_million_lines_is_refused_with_its_count_before_anything_loads(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    big = tmp_path / "big.jsonl"
    big.write_bytes(b'{"command": "go", "expected": ["surface"]}\n' * 1_000_000)  # 44 MB: under the 64 MiB cap
    # No such vehicle: the count refuses the file first, before the spec or the model would load.
    result = run_cli(capsys, "evaluate", "no_such_vehicle", "--test-file", str(big), "--no-confidence")
    assert_one_error_line(
        result, contains=f"test file has 1,000,000 lines, more than the {MAX_TEST_LINES:,} cases one run takes"
    )
    dev = run_cli(capsys, "calibrate", "no_such_vehicle", "--dev", str(big))
    assert_one_error_line(dev, contains="development file has 1,000,000 lines")


def test_a_last_line_without_newline_counts(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    edge = tmp_path / "edge.jsonl"
    edge.write_bytes(b"{}\n" * MAX_TEST_LINES + b"{}")
    result = run_cli(capsys, "evaluate", "no_such_vehicle", "--test-file", str(edge))
    assert_one_error_line(result, contains=f"has {MAX_TEST_LINES + 1:,} lines")


def test_a_large_file_is_evaluated_behind_a_bar_per_stage(
    toy_model: dict[str, str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    for key, value in toy_model.items():
        monkeypatch.setenv(key, value)
    cases = _write(tmp_path / "cases.jsonl", 3000)
    result = run_cli(
        capsys, "evaluate", "toy_gate", "--test-file", str(cases), "--no-confidence", "--out", str(tmp_path / "r")
    )
    assert result.code == 0, result.err
    stages = [stage for stage in ("reading", "prompts", "plans", "comparison plans") if f"{stage}: " in result.err]
    assert stages == ["reading", "prompts", "plans", "comparison plans"], result.err[-2000:]
    assert "embedding" not in result.err  # no confidence and no novelty limit: nothing to embed
    report = json.loads((tmp_path / "r" / "report.json").read_text(encoding="utf-8"))
    assert len(report["results"]) == 3000
    assert {r["similarity"] for r in report["results"]} == {None}


def test_with_confidence_the_commands_are_embedded_once_each_behind_a_bar(
    toy_model: dict[str, str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    for key, value in toy_model.items():
        monkeypatch.setenv(key, value)
    cases = _write(tmp_path / "cases.jsonl", 30)
    result = run_cli(capsys, "evaluate", "toy_gate", "--test-file", str(cases), "--out", str(tmp_path / "r"))
    assert result.code == 0, result.err
    assert "embedding: 100%" in result.err and "3/3" in result.err  # 30 commands, 3 distinct
    report = json.loads((tmp_path / "r" / "report.json").read_text(encoding="utf-8"))
    by_command: dict[str, set[float]] = {}
    for r in report["results"]:
        by_command.setdefault(r["command"], set()).add(r["similarity"])
    assert len(by_command) == 3 and all(len(s) == 1 for s in by_command.values())


def test_the_novelty_index_embeds_each_distinct_command_once() -> None:
    index = NoveltyIndex(embed_commands(["cross the gate", "catch the ring"]))
    seen: list[tuple[str, int, int]] = []
    commands = ["cross the gate", "  cross   the gate ", "surface", "cross the gate", "surface"]
    similarities = index.similarity(commands, progress=lambda *p: seen.append(p))
    assert seen[0] == ("embedding", 0, 2) and seen[-1] == ("embedding", 2, 2)  # two distinct after normalising
    assert similarities[0] == similarities[1] == similarities[3] == pytest.approx(1.0, abs=1e-5)
    assert similarities[2] == similarities[4] < 0.9
    alone = index.similarity(["surface"])
    assert alone[0] == pytest.approx(similarities[2], abs=1e-6)  # the same figure as when embedded in a batch


def test_each_stage_shows_its_bar_before_its_first_batch_runs() -> None:
    # A batch of a real model takes seconds on a CPU: the bar must be on screen while the first one runs.
    spec = load_spec(TOY_SPEC)
    host = PluginHost().load(entry_points=False)
    known = [Case("cross the gate", ("pass through",), {"buoys_found": 2}), Case("go up to the surface", ("surface",))]
    planner = LookupPlanner(plans={c.command: ", ".join(c.expected) for c in known})
    cases = known * 50  # 100 items: 13 scoring batches of 8 (plans with confidence), four comparison batches of 32
    items = items_from_cases(host.vehicle_for(spec), cases)
    seen: list[tuple[str, int, int]] = []  # (stage, done, generate calls so far)

    def progress(stage: str, done: int, total: int) -> None:
        assert total == len(items)
        seen.append((stage, done, len(planner.calls)))

    evaluate_items(host.vehicle_for(spec), planner, items, batch_size=32, confidence_batch=8, progress=progress)
    stages = list(dict.fromkeys(stage for stage, _, _ in seen))
    assert stages == ["plans", "comparison plans"]  # the plans are decoded in the confidence batches
    for stage in stages:
        first = next(s for s in seen if s[0] == stage)
        earlier = [s for s in seen if s[0] != stage and seen.index(s) < seen.index(first)]
        calls_before = earlier[-1][2] if earlier else 0
        assert first[1] == 0 and first[2] == calls_before, (stage, seen)  # drawn at 0, no batch run in between
        assert [s for s in seen if s[0] == stage][-1][1] == len(items)
