"""The decision rule shared by the manager and the evaluation: every path, and the fitted decision file."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from mmframework.confidence.decision import (
    DECISION_FILE,
    DecisionPolicy,
    FittedDecision,
    NoveltyLimit,
    decide,
    policy_for,
)
from mmframework.errors import MmfError
from mmframework.plugins import make_host

THESIS = DecisionPolicy(scheme="thesis", beta=0.8, threshold=50.0, skip_tag="skip", confirm_tags=frozenset({"wipe"}))


def codes(*args: object, **kwargs: object) -> tuple[str, list[str]]:
    d = decide(*args, **kwargs)  # type: ignore[arg-type]
    return d.action, [r.code for r in d.reasons]


def test_each_path_of_the_rule() -> None:
    assert codes([], [], THESIS) == ("clarify", ["empty_plan"])
    assert codes(["fly"], ["fly"], THESIS, oc=100, src=100) == ("clarify", ["unknown_tags"])
    assert codes(["skip"], [], THESIS, oc=0, src=0) == ("skip", ["skip_plan"])
    assert codes(["survey"], [], THESIS, oc=100, src=100) == ("execute", [])
    assert codes(["survey"], [], THESIS, oc=30, src=100) == ("clarify", ["low_confidence"])
    assert codes(["survey"], [], THESIS) == ("execute", ["not_scored"])
    assert codes(["survey", "wipe"], [], THESIS, oc=100, src=100) == ("execute", ["confirm_always"])


def test_thesis_cs_equal_to_the_threshold_runs() -> None:
    # CS = 0.8 * 50 + 0.2 * 50 = 50: equal to the threshold is accepted (thesis 4.4: CS below it asks).
    d = decide(["survey"], [], THESIS, oc=50, src=50)
    assert d.action == "execute" and d.score == pytest.approx(50.0)
    assert decide(["survey"], [], THESIS, oc=45, src=50).action == "clarify"


def test_novelty_asks_only_below_the_limit_and_names_it() -> None:
    limited = dataclasses.replace(THESIS, novelty_limit=0.6)
    d = decide(["survey"], [], limited, oc=100, src=100, similarity=0.3)
    assert d.action == "clarify" and [r.code for r in d.reasons] == ["novel_request"]
    assert "similarity 0.30 below 0.60" in d.explain()
    assert decide(["survey"], [], limited, oc=100, src=100, similarity=0.6).action == "execute"
    # The thesis scheme without a limit never decides on novelty.
    assert decide(["survey"], [], THESIS, oc=100, src=100, similarity=0.0).action == "execute"


def fitted(threshold: float = 50.0, limit: float | None = 0.5) -> FittedDecision:
    return FittedDecision((-6.0, 4.0, 1.0, 4.0), threshold, limit, "unit data", 10, 0.01, {"auroc_fitted": 0.9})


def test_fitted_scheme_scores_with_the_logistic() -> None:
    fit = fitted()
    policy = DecisionPolicy("fitted", 0.8, fit.threshold, "skip", fitted=fit, novelty_limit=fit.novelty_limit)
    sure = decide(["survey"], [], policy, oc=100, src=100, similarity=0.95)
    unsure = decide(["survey"], [], policy, oc=10, src=100, similarity=0.95)
    assert sure.action == "execute" and sure.score == pytest.approx(100 * fit.probability(100, 100, 0.95))
    assert unsure.action == "clarify" and unsure.reasons[0].code == "low_confidence"
    assert sure.score is not None and unsure.score is not None and sure.score > unsure.score
    # Lower similarity lowers the fitted score even above the limit.
    assert fit.probability(100, 100, 0.6) < fit.probability(100, 100, 0.95)


def test_fitted_decision_round_trips_and_bad_files_are_one_line(tmp_path: Path) -> None:
    fit = fitted()
    fit.save(tmp_path)
    assert FittedDecision.load(tmp_path) == fit
    assert FittedDecision.load(tmp_path / "nowhere") is None
    (tmp_path / DECISION_FILE).write_text('{"features": ["oc"]}')
    with pytest.raises(MmfError, match=r"decision.json: not a fitted decision .*run `mmf calibrate` again"):
        FittedDecision.load(tmp_path)


def test_the_spec_selects_the_scheme(tmp_path: Path) -> None:
    spec = make_host().load_vehicle("rami_poc")
    assert spec.confidence.novelty_limit == "fitted"  # the bundled default: the thesis scheme plus a fitted limit
    with pytest.raises(MmfError, match=r"no fitted novelty limit in .*: run `mmf calibrate rami_poc --novelty-only`"):
        policy_for(spec, tmp_path)
    NoveltyLimit(0.45, 0.02, ("dev.jsonl",)).save(tmp_path)
    assert policy_for(spec, tmp_path).novelty_limit == 0.45
    thesis = policy_for(spec, tmp_path)
    assert (thesis.scheme, thesis.beta, thesis.threshold) == ("thesis", 0.8, 50.0)
    assert thesis.confirm_tags == frozenset({"clear memory"})  # RAMI declares it
    wanting = spec.model_copy(update={"confidence": spec.confidence.model_copy(update={"decision": "fitted"})})
    with pytest.raises(MmfError, match=r"no fitted decision in .*: run `mmf calibrate rami_poc`"):
        policy_for(wanting, tmp_path)
    fitted(threshold=70.0, limit=0.4).save(tmp_path)
    chosen = policy_for(wanting, tmp_path)
    assert (chosen.scheme, chosen.threshold, chosen.novelty_limit) == ("fitted", 70.0, 0.4)


def test_the_thesis_scheme_takes_the_spec_novelty_limit_and_without_one_is_the_thesis(tmp_path: Path) -> None:
    spec = make_host().load_vehicle("rami_poc")
    plain = spec.model_copy(update={"confidence": spec.confidence.model_copy(update={"novelty_limit": None})})
    limited = spec.model_copy(update={"confidence": spec.confidence.model_copy(update={"novelty_limit": 0.5})})
    assert policy_for(plain, tmp_path).novelty_limit is None
    assert policy_for(limited, tmp_path).novelty_limit == 0.5
    tags = ["surface"]
    assert decide(tags, [], policy_for(plain, tmp_path), oc=100.0, src=100.0, similarity=0.2).action == "execute"
    novel = decide(tags, [], policy_for(limited, tmp_path), oc=100.0, src=100.0, similarity=0.2)
    assert novel.action == "clarify" and [r.code for r in novel.reasons] == ["novel_request"]
    assert decide(tags, [], policy_for(limited, tmp_path), oc=100.0, src=100.0, similarity=0.5).action == "execute"
