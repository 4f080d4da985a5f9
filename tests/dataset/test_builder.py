"""The RAMI PoC dataset has the thesis's shape (4.3.1, 7.1): counts, ratios, split, tags, determinism."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import pytest

from mmframework.dataset import Dataset, Record, build_dataset, dataset_hash, to_jsonl, write_dataset
from mmframework.dataset.batches import plan_batches
from mmframework.dataset.states import StateSampler, options
from mmframework.spec import VehicleSpec

ANSWERS = {"1.0", "0.5", "0.0"}


def _plan_records(dataset: Dataset) -> list[Record]:
    return [r for r in (*dataset.train, *dataset.val) if r.prompt_type != "self_reflection"]


def test_shape_matches_the_thesis(rami_dataset: Dataset, rami_spec: VehicleSpec) -> None:
    stats = rami_dataset.stats
    assert stats.unique_patterns == 22  # the 21 patterns of thesis 7.1, plus skip
    # 100 per pattern, 15 for the confirm-only clear memory, 300 for skip (room for the writers' refusals)
    assert stats.plan_examples == 20 * 100 + 15 + 300
    assert set(stats.patterns.values()) == {100, 15, 300}
    assert stats.patterns["clear memory"] == 15
    assert stats.patterns["skip"] == 300
    assert stats.max_per_pattern == 300
    assert stats.test == 21 * 10 + 2  # one tenth of each batch
    assert stats.test_patterns["clear memory"] == 2
    assert rami_spec.dataset.self_reflection_per_batch == 60
    assert sum(stats.self_reflection.values()) == 22 * 60


def test_every_batch_has_the_prompt_type_ratio(rami_dataset: Dataset) -> None:
    by_batch: dict[str, Counter[str]] = {}
    for record in _plan_records(rami_dataset):
        by_batch.setdefault(record.batch_id, Counter())[record.prompt_type] += 1
    failure_batches = {"gate_find_two", "find_check_pipes", "skip"}
    for batch_id, counts in by_batch.items():
        main, clarification = {"clear_memory": (10, 5), "skip": (210, 90)}.get(batch_id, (70, 30))
        # A batch may mix classic and failure prompts (one plan reached both ways); together they are the 70.
        assert counts["clarification"] == clarification, batch_id
        assert counts["classic"] + counts["failure"] == main, batch_id
        assert (counts["failure"] > 0) == (batch_id in failure_batches), batch_id
    test_counts: dict[str, Counter[str]] = {}
    for record in rami_dataset.test:
        test_counts.setdefault(record.batch_id, Counter())[record.prompt_type] += 1
    for batch_id, counts in test_counts.items():
        main, clarification = (1, 1) if batch_id == "clear_memory" else (7, 3)
        assert counts["clarification"] == clarification, batch_id
        assert counts["classic"] + counts["failure"] == main, batch_id


def test_clarifications_both_confirm_and_correct(rami_dataset: Dataset) -> None:
    kinds: dict[str, set[bool]] = {}
    for record in _plan_records(rami_dataset):
        if record.prompt_type == "clarification":
            assert record.previous_response is not None and record.clarification
            confirmed = ", ".join(record.previous_response) == record.target
            kinds.setdefault(record.batch_id, set()).add(confirmed)
    assert all(found == {True, False} for found in kinds.values()), kinds


def test_split_is_a_shuffled_eighty_twenty(rami_dataset: Dataset) -> None:
    total = len(rami_dataset.train) + len(rami_dataset.val)
    assert total == 2315 + 22 * 60
    assert len(rami_dataset.val) == round(total * 0.2)
    first = [r.batch_id for r in rami_dataset.train[:50]]
    assert len(set(first)) > 10, "train is not shuffled"
    assert {r.prompt_type for r in rami_dataset.val} >= {"classic", "clarification", "self_reflection"}


def test_targets_use_only_declared_tags(rami_dataset: Dataset, rami_spec: VehicleSpec) -> None:
    tags = set(rami_spec.tags)
    for record in (*rami_dataset.train, *rami_dataset.val, *rami_dataset.test):
        if record.prompt_type == "self_reflection":
            assert record.target in ANSWERS
            assert record.reflected_plan and set(record.reflected_plan) <= tags
        else:
            assert set(record.target.split(", ")) <= tags, record.target
        assert set(record.previous_response or ()) <= tags


def test_test_set_uses_only_test_variations(rami_dataset: Dataset, rami_spec: VehicleSpec) -> None:
    requests = rami_spec.dataset.requests
    train_commands = {c for v in requests.values() for c in v.train}
    test_commands = {c for v in requests.values() for c in v.test}
    assert {r.command for r in rami_dataset.test} <= test_commands
    # Training commands are the train variations and the writers' phrasings, 30% of them with noise
    # (dataset.augmentation): never a test command, and mostly a known one verbatim.
    known = train_commands | {t for texts in rami_spec.dataset.phrasings.values() for t in texts}
    commands = [r.command for r in (*rami_dataset.train, *rami_dataset.val)]
    assert not set(commands) & test_commands
    assert sum(c in known for c in commands) >= 0.6 * len(commands)
    for record in rami_dataset.test:
        assert f"Command: {record.command}\n" in record.prompt


def test_memory_states_keep_the_plan_and_the_constraints(rami_dataset: Dataset, rami_spec: VehicleSpec) -> None:
    sampler = StateSampler(rami_spec)
    entries = {b.id: b.entries for b in plan_batches(rami_spec)}
    names = [f.name for f in rami_spec.memory]
    for record in (*rami_dataset.train, *rami_dataset.val, *rami_dataset.test):
        assert list(record.memory) == names
        state = tuple(record.memory[n] for n in names)
        assert sampler.allowed(state)
        fits = [sampler.matches(state, a) for e in entries[record.batch_id] for a in e.plan.memory]
        assert any(fits), (record.batch_id, record.memory)


def test_named_values_are_all_used(rami_dataset: Dataset, rami_spec: VehicleSpec) -> None:
    # "any of" lists and unnamed fields take every allowed value somewhere in a batch of 100.
    ring = {r.memory["ring"] for r in rami_dataset.train if r.batch_id == "catch_ring"}
    assert ring == set(options(rami_spec.memory_field("ring"), ["untouched", "touched"]))
    buoys = {r.memory["yellow_buoys"] for r in rami_dataset.train if r.batch_id == "survey"}
    assert buoys == {0, 1, 2}


def test_context_dependence_is_marked(rami_dataset: Dataset) -> None:
    marks = {r.batch_id: r.context_dependent for r in rami_dataset.train}
    assert marks["gate_find_one"] and marks["waypoint_move"] and marks["close_valve"]
    assert not marks["survey"] and not marks["ring_up"] and not marks["skip"]


def test_self_reflection_answers_match_the_judged_plan(rami_dataset: Dataset, rami_spec: VehicleSpec) -> None:
    plans = {b.id: b.plan for b in plan_batches(rami_spec)}
    every_plan = set(plans.values())
    counts: Counter[str] = Counter()
    for record in (*rami_dataset.train, *rami_dataset.val):
        if record.prompt_type != "self_reflection":
            continue
        counts[record.target] += 1
        right = plans[record.batch_id]
        assert record.reflected_plan is not None
        assert record.prompt.endswith("- 0.0 if incorrect")
        assert f'plan step: "{", ".join(record.reflected_plan)}"' in record.prompt
        if record.target == "1.0":
            assert record.reflected_plan == right
        elif record.target == "0.0":
            assert record.reflected_plan != right
        else:
            assert record.reflected_plan not in every_plan
            assert set(record.reflected_plan) & set(right)
    assert counts == {"1.0": 528, "0.0": 528, "0.5": 264}  # 2 : 2 : 1 of 22 batches x 60


def test_same_seed_gives_identical_files(rami_spec: VehicleSpec, rami_dataset: Dataset, tmp_path: Path) -> None:
    again = build_dataset(rami_spec)  # no host: same records, the bundled plugins add nothing
    write_dataset(rami_dataset, tmp_path / "a")
    write_dataset(again, tmp_path / "b")
    for name in ("train.jsonl", "val.jsonl", "test.jsonl", "stats.json"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    assert dataset_hash(again) == dataset_hash(rami_dataset) == rami_dataset.stats.sha256


def test_another_seed_gives_other_files(rami_spec: VehicleSpec, rami_dataset: Dataset) -> None:
    other = build_dataset(rami_spec, seed=rami_dataset.stats.seed + 1)
    assert to_jsonl(other.train) != to_jsonl(rami_dataset.train)
    assert to_jsonl(other.test) != to_jsonl(rami_dataset.test)
    assert dataset_hash(other) != dataset_hash(rami_dataset)
    assert other.stats.patterns == rami_dataset.stats.patterns


def test_written_files_hold_the_records(rami_dataset: Dataset, tmp_path: Path) -> None:
    out = write_dataset(rami_dataset, tmp_path / "ds")
    lines = (out / "train.jsonl").read_text(encoding="utf-8").splitlines()
    assert len(lines) == len(rami_dataset.train)
    first = json.loads(lines[0])
    assert first == rami_dataset.train[0].to_dict()
    assert set(first) >= {"prompt", "target", "prompt_type", "batch_id", "command", "memory", "context_dependent"}
    stats = json.loads((out / "stats.json").read_text(encoding="utf-8"))
    assert stats["plan_examples"] == 2315 and stats["unique_patterns"] == 22
    assert stats["sha256"] == dataset_hash(rami_dataset)


@pytest.mark.parametrize("prompt_type", ["classic", "clarification", "self_reflection"])
def test_record_fields_per_prompt_type(rami_dataset: Dataset, prompt_type: str) -> None:
    # A self-reflection record judges a plan prompt, so one over a failure prompt carries its fields too.
    record = next(
        r
        for r in rami_dataset.train
        if r.prompt_type == prompt_type and (prompt_type != "self_reflection" or r.previous_response is None)
    )
    keys = set(record.to_dict())
    base = {"prompt", "target", "prompt_type", "batch_id", "command", "memory", "context_dependent"}
    expected = {
        "classic": base,
        "clarification": base | {"previous_response", "clarification"},
        "self_reflection": base | {"reflected_plan"},
    }[prompt_type]
    assert keys == expected


def test_keyword_filter_off_shows_the_whole_memory(rami_spec: VehicleSpec) -> None:
    dataset = build_dataset(rami_spec, filtering=False)
    assert dataset.stats.filtering is False
    for record in dataset.test:
        knowledge = record.prompt.splitlines()[1]
        assert "Target " in knowledge and "yellow buoys" in knowledge and "Main pipe " in knowledge


def test_zeno_builds_with_its_missions_file_operations() -> None:
    from mmframework.plugins import make_host
    from mmframework.prompts import available_operations

    host = make_host()
    spec = host.load_vehicle("zeno_ros")
    dataset = build_dataset(host.vehicle_for(spec))
    tags = set(available_operations(host.vehicle_for(spec)))
    for record in (*dataset.train, *dataset.val, *dataset.test):
        plan = record.reflected_plan if record.prompt_type == "self_reflection" else tuple(record.target.split(", "))
        assert plan is not None and set(plan) <= tags
        assert isinstance(record.memory[spec.memory[0].name], list)
    reflections = {
        (r.reflected_plan, r.target) for r in dataset.train + dataset.val if r.prompt_type == "self_reflection"
    }
    plans_by_answer: dict[str, set[tuple[str, ...] | None]] = {}
    for plan, answer in reflections:
        plans_by_answer.setdefault(answer, set()).add(plan)
    assert not plans_by_answer["0.0"] & plans_by_answer["0.5"]


def test_a_larger_training_batch_keeps_its_test_examples(tmp_path: Path) -> None:
    from mmframework.spec import load_spec

    base = (Path(__file__).resolve().parents[1] / "spec" / "valid_base.yaml").read_text(encoding="utf-8")
    spec_file = tmp_path / "vehicle.yaml"
    spec_file.write_text(base.replace("      plan: [go]\n", "      plan: [go]\n      examples: 30\n"))
    assert plan_batches(load_spec(spec_file))[0].test_size == 3  # examples times test_fraction 0.1
    spec_file.write_text(
        base.replace("      plan: [go]\n", "      plan: [go]\n      examples: 30\n      test_examples: 1\n")
    )
    spec = load_spec(spec_file)
    assert (plan_batches(spec)[0].size, plan_batches(spec)[0].test_size) == (30, 1)
    assert len(build_dataset(spec).test) == 1 and len(build_dataset(spec).train) + len(build_dataset(spec).val) > 30
