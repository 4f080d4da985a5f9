"""Noise augmentation of training commands: deterministic, a share of the commands, never in a keyword."""

from __future__ import annotations

import random

import pytest

from mmframework.dataset import build_dataset
from mmframework.dataset.noise import CommandNoise
from mmframework.errors import SpecError
from mmframework.memory import selected_fields
from mmframework.plugins import make_host
from mmframework.spec.mirrors import training_variations
from mmframework.spec.models import NoiseSpec, VehicleSpec


@pytest.fixture(scope="module")
def rami() -> VehicleSpec:
    return make_host().load_vehicle("rami_poc")


def _keywords(spec: VehicleSpec) -> list[str]:
    return sorted({k for ks in spec.keyword_filters.fields.values() for k in ks})


def test_noise_never_changes_the_memory_the_prompt_shows(rami: VehicleSpec) -> None:
    """Every keyword stays as typed and none is made, so the keyword filter picks the same fields."""
    noise = CommandNoise(NoiseSpec(share=1.0, typos=1.0), _keywords(rami), random.Random(5))
    changed = 0
    for variations in training_variations(rami).values():
        for command in variations:
            for _ in range(3):
                noisy = noise(command)
                changed += noisy != command
                assert selected_fields(rami, noisy) == selected_fields(rami, command), (command, noisy)
    assert changed > 0.9 * 3 * sum(len(v) for v in training_variations(rami).values())


def test_noise_is_a_share_of_the_commands_and_repeats_with_its_seed() -> None:
    settings = NoiseSpec(share=0.3)
    commands = [f"navigate to the waypoint number {i} please" for i in range(2000)]
    first, again, other = (list(map(CommandNoise(settings, [], random.Random(s)), commands)) for s in (9, 9, 10))
    assert first == again and first != other
    share = sum(a != b for a, b in zip(first, commands, strict=True)) / len(commands)
    assert 0.25 < share < 0.32  # noise drawn but that changed nothing (rare) keeps the command


def test_the_builder_adds_noise_to_training_commands_only(rami: VehicleSpec) -> None:
    plain = rami.model_copy(update={"dataset": rami.dataset.model_copy(update={"augmentation": None})})
    noisy = rami.model_copy(update={"dataset": rami.dataset.model_copy(update={"augmentation": NoiseSpec(share=0.5)})})
    host = make_host()
    clean_data, noisy_data = build_dataset(host.vehicle_for(plain)), build_dataset(host.vehicle_for(noisy))
    assert clean_data.test == noisy_data.test  # the test split stays as written
    known = {c.lower() for vs in training_variations(rami).values() for c in vs}
    fresh = [r.command for r in noisy_data.train if r.prompt_type == "classic" and r.command.lower() not in known]
    assert len(fresh) > 200
    assert all(r.command.lower() in known for r in clean_data.train if r.prompt_type == "classic")


def test_a_filler_that_is_a_keyword_is_refused(rami: VehicleSpec) -> None:
    data = rami.model_dump(mode="json")
    data["dataset"]["augmentation"] = {"fillers": ["please", "the gate"]}
    with pytest.raises(
        SpecError, match=r"dataset\.augmentation\.fillers\.1: filler 'the gate' holds the keyword 'gate'"
    ):
        VehicleSpec.model_validate(data)


def test_the_words_that_tell_requests_apart_are_never_edited() -> None:
    zeno = make_host().load_vehicle("zeno_ros")
    mirrored = sorted({w for m in zeno.dataset.mirrors for pair in m.words.items() for w in pair})
    noise = CommandNoise(NoiseSpec(share=1.0, typos=1.0), [*mirrored, "plan"], random.Random(3))
    for command in ("survey the north east quadrant", "reach the southwest goal", "map the buoys with plan B"):
        words = {w.lower() for w in command.split() if w.lower() in {*map(str.lower, mirrored), "plan"}}
        for _ in range(50):
            assert words <= {w.lower().strip(".!?,") for w in noise(command).split()}
