"""Mirrored request variations: symmetric requests learn from each other's phrasings, never from the test set."""

from __future__ import annotations

from pathlib import Path

import pytest

from mmframework.dataset import build_dataset
from mmframework.errors import SpecError
from mmframework.plugins import make_host
from mmframework.spec import load_spec
from mmframework.spec.mirrors import WordSwap, training_variations
from mmframework.spec.models import RequestMirror

from .conftest import write_spec

EAST_WEST = {"east": "west", "NE": "NW", "right": "left"}
REQUESTS = {
    "go_east": {"train": ["head east", "go to the NE corner", "drive right away"], "test": ["go to the NW corner"]},
    "go_west": {"train": ["turn to the right side", "sail west"], "test": ["the west, please"]},
}
PLANS = [
    {"id": "east", "request": "go_east", "plan": ["find buoy"]},
    {"id": "west", "request": "go_west", "plan": ["pass gate"]},
]


def _mirror(**changes: object) -> dict[str, object]:
    return {"words": EAST_WEST, "requests": {"go_east": "go_west"}, "unless": ["right away"], **changes}


def test_word_swap_keeps_case_whole_words_and_both_ways() -> None:
    swap = WordSwap(RequestMirror.model_validate(_mirror()))
    assert swap("Go EAST to the NE, not the West") == "Go WEST to the NW, not the East"
    assert swap("the north-east quarter, on the right-hand side") == "the north-west quarter, on the left-hand side"
    assert swap("eastern bank") is None  # "east" inside a longer word is not a whole word
    assert swap("drive right away to the east") is None  # a pinned phrase keeps the whole text out


def test_each_request_gets_the_others_mirrored_train_variations(tmp_path: Path) -> None:
    spec = load_spec(write_spec(tmp_path, requests=REQUESTS, plans=PLANS, mirrors=[_mirror()]))
    variations = training_variations(spec)
    # "go to the NE corner" mirrors to a test variation of go_west: dropped, the test set stays unseen.
    assert variations["go_east"] == (
        "head east",
        "go to the NE corner",
        "drive right away",
        "turn to the left side",
        "sail east",
    )
    assert variations["go_west"] == ("turn to the right side", "sail west", "head west")


def test_a_later_mirror_also_mirrors_the_earlier_ones_output(tmp_path: Path) -> None:
    requests = {
        "ne": {"train": ["survey the NE"], "test": ["x"]},
        "nw": {"train": ["nw only"], "test": ["y"]},
        "se": {"train": ["se only"], "test": ["z"]},
        "sw": {"train": ["sw only"], "test": ["w"]},
    }
    plans = [{"id": name, "request": name, "plan": ["surface"]} for name in requests]
    north_south = {"words": {"NE": "SE", "NW": "SW"}, "requests": {"ne": "se", "nw": "sw"}}
    east_west = {"words": {"NE": "NW", "SE": "SW"}, "requests": {"ne": "nw", "se": "sw"}}
    spec = load_spec(write_spec(tmp_path, requests=requests, plans=plans, mirrors=[east_west, north_south]))
    assert "survey the SW" in training_variations(spec)["sw"]


def test_the_dataset_draws_mirrored_commands_for_training_only(tmp_path: Path) -> None:
    spec = load_spec(write_spec(tmp_path, requests=REQUESTS, plans=PLANS, mirrors=[_mirror()]))
    dataset = build_dataset(spec)
    commands = {r.command for r in dataset.train + dataset.val if r.prompt_type == "classic"}
    assert "sail east" in commands and "head west" in commands
    test_commands = {r.command for r in dataset.test}
    assert test_commands <= {t for group in REQUESTS.values() for t in group["test"]}


def test_no_mirrors_leaves_the_variations_as_written(tmp_path: Path) -> None:
    spec = load_spec(write_spec(tmp_path, requests=REQUESTS, plans=PLANS))
    assert training_variations(spec) == {name: tuple(group["train"]) for name, group in REQUESTS.items()}


@pytest.mark.parametrize(
    ("mirror", "field"),
    [
        (
            _mirror(requests={"go_east": "go_north"}),
            r"dataset\.mirrors\.0\.requests\.go_east: unknown request 'go_north'",
        ),
        (_mirror(requests={"go_up": "go_west"}), r"dataset\.mirrors\.0\.requests: unknown request 'go_up'"),
        (_mirror(words={"east": "East"}), r"dataset\.mirrors\.0\.words\.east: a mirrored word needs a different"),
    ],
)
def test_bad_mirrors_name_the_field(tmp_path: Path, mirror: dict[str, object], field: str) -> None:
    with pytest.raises(SpecError, match=field):
        load_spec(write_spec(tmp_path, requests=REQUESTS, plans=PLANS, mirrors=[mirror]))


def test_zeno_quadrants_learn_from_each_other() -> None:
    spec = make_host().load_vehicle("zeno_ros")
    variations = training_variations(spec)
    tests = {t.lower() for group in spec.dataset.requests.values() for t in group.test}
    for name in ("survey_ne", "survey_nw", "survey_se", "survey_sw"):
        own = spec.dataset.requests[name].train
        assert len(variations[name]) > 1.5 * len(own)
        assert not {v.lower() for v in variations[name]} & tests
    # The gate pins a phrasing to the NE quadrant: it is never mirrored.
    assert not any("gate" in v for v in variations["survey_sw"] if v not in spec.dataset.requests["survey_sw"].train)
