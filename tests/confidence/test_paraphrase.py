"""The lexical paraphraser: deterministic, keyword-preserving when cool, more distant when hot."""

from __future__ import annotations

import statistics

import pytest

from mmframework.confidence.paraphrase import LexicalParaphraser, filter_keywords, keywords_present
from mmframework.spec.models import VehicleSpec

COMMANDS = ["cross the gate", "pass through the gate", "catch the ring", "go up to the surface", "surface"]


def _distance(a: str, b: str) -> int:
    """Word-level edit distance."""
    x, y = a.lower().split(), b.lower().split()
    row = list(range(len(y) + 1))
    for i, wx in enumerate(x, 1):
        prev, row[0] = row[0], i
        for j, wy in enumerate(y, 1):
            prev, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, prev + (wx != wy))
    return row[-1]


def test_same_seed_same_variants(toy_spec: VehicleSpec) -> None:
    para = LexicalParaphraser(toy_spec)
    first = para.paraphrase("pass through the gate", 7, temperature=0.9, seed=5)
    assert first == LexicalParaphraser(toy_spec).paraphrase("pass through the gate", 7, temperature=0.9, seed=5)
    assert len(first) == 7
    assert first != para.paraphrase("pass through the gate", 7, temperature=0.9, seed=6)


def test_zero_temperature_returns_the_command(toy_spec: VehicleSpec) -> None:
    assert (
        LexicalParaphraser(toy_spec).paraphrase(" cross  the gate", 3, temperature=0, seed=1) == ["cross the gate"] * 3
    )


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("temperature", [0.3, 0.9, 1.0])
def test_keywords_kept_at_low_temperature(toy_spec: VehicleSpec, command: str, temperature: float) -> None:
    keywords = filter_keywords(toy_spec)
    want = keywords_present(command, keywords)
    for seed in range(20):
        for variant in LexicalParaphraser(toy_spec).paraphrase(command, 7, temperature=temperature, seed=seed):
            assert keywords_present(variant, keywords) == want, variant


def test_high_temperature_may_change_keywords_and_requests(toy_spec: VehicleSpec) -> None:
    keywords = filter_keywords(toy_spec)
    para = LexicalParaphraser(toy_spec)
    variants = [v for seed in range(20) for v in para.paraphrase("cross the gate", 7, temperature=1.8, seed=seed)]
    assert any(keywords_present(v, keywords) != {"gate"} for v in variants)


def test_only_high_temperature_swaps_in_other_request_variations(toy_spec: VehicleSpec) -> None:
    bare = toy_spec.model_copy(
        update={"confidence": toy_spec.confidence.model_copy(update={"synonyms": {}, "fillers": []})}
    )
    para = LexicalParaphraser(bare)
    others = {"go through the gate", "pass through the gate"}
    cool = {v for seed in range(20) for v in para.paraphrase("cross the gate", 7, temperature=0.9, seed=seed)}
    hot = {v for seed in range(20) for v in para.paraphrase("cross the gate", 7, temperature=1.5, seed=seed)}
    assert cool == {"cross the gate"}
    assert others <= hot


def test_variants_stray_further_when_hotter(toy_spec: VehicleSpec) -> None:
    para = LexicalParaphraser(toy_spec)

    def mean_distance(t: float) -> float:
        return statistics.mean(
            _distance(c, v)
            for c in COMMANDS
            for seed in range(10)
            for v in para.paraphrase(c, 7, temperature=t, seed=seed)
        )

    cool, warm, hot = mean_distance(0.1), mean_distance(0.9), mean_distance(1.8)
    assert cool < warm < hot


def test_variants_differ_from_each_other_when_possible(toy_spec: VehicleSpec) -> None:
    variants = LexicalParaphraser(toy_spec).paraphrase("pass through the gate", 7, temperature=0.9, seed=2)
    assert len(set(variants)) >= 4


def test_lexical_paraphraser_is_reused_per_spec_object(toy_spec: VehicleSpec) -> None:
    same = LexicalParaphraser.for_spec(toy_spec)
    assert LexicalParaphraser.for_spec(toy_spec) is same
    assert LexicalParaphraser.for_spec(toy_spec.model_copy()) is not same


def test_keyword_set_matches_whole_words_only(toy_spec: VehicleSpec) -> None:
    from mmframework.confidence.paraphrase import KeywordSet

    keywords = KeywordSet(["gate", "yellow buoy"])
    assert keywords.present("cross the Gate now") == {"gate"}
    assert keywords.present("gateway to the yellow  buoy") == {"yellow buoy"}
    assert keywords.present("buoy yellow") == frozenset()


def test_test_variations_never_reveal_their_request() -> None:
    # A swap to a training variation of the right request would leak the test label into OC.
    from mmframework.plugins import make_host

    spec = make_host().load_vehicle("rami_poc")
    bare = spec.model_copy(update={"confidence": spec.confidence.model_copy(update={"synonyms": {}, "fillers": []})})
    para = LexicalParaphraser(bare)
    train = {v.lower() for r in spec.dataset.requests.values() for v in r.train}
    for request in spec.dataset.requests.values():
        for command in request.test[:3]:
            variants = para.paraphrase(command, 7, temperature=1.9, seed=0)
            assert not train & {v.lower() for v in variants}, command


def _bare(spec: VehicleSpec, **update: object) -> VehicleSpec:
    """``spec`` without synonyms and fillers, so word dropout is the only edit left."""
    confidence = spec.confidence.model_copy(update={"synonyms": {}, "fillers": [], **update})
    return spec.model_copy(update={"confidence": confidence})


LONG_COMMAND = "do not pass through the gate yet, just find both of the 2 yellow buoys for me"


def test_word_dropout_leaves_out_words_of_long_commands_only(toy_spec: VehicleSpec) -> None:
    para = LexicalParaphraser(_bare(toy_spec, word_dropout=0.5))
    variants = [v for seed in range(10) for v in para.paraphrase(LONG_COMMAND, 7, temperature=0.9, seed=seed)]
    assert any(len(v.split()) < len(LONG_COMMAND.split()) for v in variants)
    # every variant keeps the original word order: it is the command with some words left out
    for variant in variants:
        words = iter(LONG_COMMAND.split())
        assert all(w in words for w in variant.split()), variant
    short = {v for seed in range(10) for v in para.paraphrase("pass through the gate", 7, temperature=0.9, seed=seed)}
    assert short == {"pass through the gate"}


def test_word_dropout_never_drops_keywords_negations_quantities_or_numbers(toy_spec: VehicleSpec) -> None:
    para = LexicalParaphraser(_bare(toy_spec, word_dropout=1.0, protected_words=["me"]))
    never = {"do", "not", "gate", "yet", "both", "2", "buoys", "me"} & set(LONG_COMMAND.split())
    for seed in range(10):
        for variant in para.paraphrase(LONG_COMMAND, 7, temperature=0.9, seed=seed):
            assert never <= set(variant.replace(",", "").split()), variant


def test_no_word_dropout_keeps_every_word(toy_spec: VehicleSpec) -> None:
    para = LexicalParaphraser(_bare(toy_spec, word_dropout=0.0))
    assert {v for seed in range(5) for v in para.paraphrase(LONG_COMMAND, 7, temperature=0.9, seed=seed)} == {
        LONG_COMMAND
    }


def test_a_mirrored_training_command_swaps_to_its_requests_other_variations() -> None:
    # dataset.mirrors makes these training variations of the mirror request, so they are looked up too.
    from mmframework.plugins import make_host
    from mmframework.spec.mirrors import training_variations

    spec = _bare(make_host().load_vehicle("zeno_ros"))
    para = LexicalParaphraser(spec)
    own = set(spec.dataset.requests["survey_nw"].train)
    survey_nw = training_variations(spec)["survey_nw"]
    group = {v.lower() for v in survey_nw}
    mirrored = next(v for v in survey_nw if v not in own)
    variants = {v.lower() for seed in range(5) for v in para.paraphrase(mirrored, 7, temperature=1.9, seed=seed)}
    assert variants & (group - {mirrored.lower()})
