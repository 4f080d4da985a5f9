"""Training-time memory variants: a classic prompt in the other memory states its plan allows."""

from __future__ import annotations

import random

from mmframework.dataset import build_dataset
from mmframework.dataset.batches import plan_batches
from mmframework.dataset.examples import ExampleMaker
from mmframework.plugins import make_host
from mmframework.spec import VehicleSpec
from mmframework.training import spec_hash, to_train_examples, with_training


def maker_for(spec: VehicleSpec) -> ExampleMaker:
    return ExampleMaker(spec, plan_batches(spec), host=None, filtering=spec.keyword_filters.enabled)


def memory_line(prompt: str) -> list[str]:
    """The prompt's memory line (what the keyword filter shows), if any."""
    return [line for line in prompt.splitlines() if line.startswith("Current knowledge:")]


def test_variants_show_only_states_that_keep_the_plan(toy_spec: VehicleSpec) -> None:
    data = build_dataset(toy_spec)
    maker = maker_for(toy_spec)
    seen = {"gate_find": set(), "gate_pass": 0, "up": 0}
    for record in data.train:
        if record.prompt_type != "classic":
            continue
        variants = maker.memory_variants(record, 6, random.Random(0))
        assert record.prompt not in variants and len(set(variants)) == len(variants)
        if record.batch_id == "gate_find":
            # buoys 0 or 1 only: "2 of 2 buoys found" is gate_pass's state, which expects another plan
            own = memory_line(record.prompt)
            assert [memory_line(v) for v in variants] == [
                [f"Current knowledge: {1 - record.memory['buoys']} of 2 buoys found."]
            ], (own, variants)
            for variant in variants:
                changed = [a for a, b in zip(record.prompt.splitlines(), variant.splitlines(), strict=True) if a != b]
                assert changed == own  # the command and the rest of the prompt are kept
            seen["gate_find"].add(record.memory["buoys"])
        else:
            # gate_pass: one state only (2 buoys need the lights on); up: no keyword shows the memory
            assert variants == ()
            seen[record.batch_id] += 1
    assert seen["gate_find"] == {0, 1} and seen["gate_pass"] and seen["up"]


def test_other_prompt_types_get_none_and_draws_are_seeded(toy_spec: VehicleSpec) -> None:
    data = build_dataset(toy_spec)
    maker = maker_for(toy_spec)
    others = [r for r in data.train if r.prompt_type != "classic"]
    assert {r.prompt_type for r in others} >= {"clarification", "self_reflection"}
    assert all(maker.memory_variants(r, 6, random.Random(0)) == () for r in others)


def test_a_state_with_many_variants_gets_at_most_the_count_drawn_per_record() -> None:
    host = make_host()
    spec = host.load_vehicle("rami_poc")
    data = build_dataset(spec, host=host)
    maker = ExampleMaker(spec, plan_batches(spec), host=host, filtering=spec.keyword_filters.enabled)
    classic = [r for r in data.train if r.prompt_type == "classic"][:60]
    draws = [maker.memory_variants(r, 2, random.Random(r.prompt)) for r in classic]
    assert max(map(len, draws)) == 2 and any(len(d) < 2 for d in draws)
    assert draws == [maker.memory_variants(r, 2, random.Random(r.prompt)) for r in classic]  # same seed, same
    assert any(maker.memory_variants(r, 2, random.Random(1)) != d for r, d in zip(classic, draws, strict=True) if d)


def test_training_examples_carry_the_variants_only_when_set(toy_spec: VehicleSpec) -> None:
    spec = with_training(toy_spec, memory_variants=3)
    assert spec_hash(spec) != spec_hash(toy_spec)
    data = build_dataset(spec)
    examples = to_train_examples(data.train, spec, paraphrased=True)
    gate = [ex for ex in examples if ex.batch_id == "gate_find" and ex.prompt_type == "classic"]
    assert gate and all(len(ex.variants) == 1 for ex in gate)
    assert all(not ex.variants for ex in examples if ex.prompt_type != "classic")
    assert all(not ex.variants for ex in to_train_examples(data.train, spec))  # validation keeps its prompts
    assert all(not ex.variants for ex in to_train_examples(data.train, toy_spec, paraphrased=True))
