"""Fitting the decision: the logistic, the novelty limit and the threshold chosen on the fitting data."""

from __future__ import annotations

import random

import pytest

from mmframework.confidence.fitting import FitExample, fit_decision, novelty_limit
from mmframework.errors import MmfError


def examples() -> list[FitExample]:
    """Right plans are consistent and seen; wrong ones split OC or lie far from the training commands."""
    rng = random.Random(3)
    out = []
    for _ in range(200):
        out.append(FitExample(rng.choice([86, 100, 100]), rng.choice([60, 100]), rng.uniform(0.7, 1.0), True))
    for _ in range(30):
        out.append(FitExample(rng.choice([29, 43, 57]), rng.choice([60, 100]), rng.uniform(0.6, 1.0), False))
    for _ in range(20):  # out of domain: constrained decoding makes them consistent, but they are novel
        out.append(FitExample(100, rng.choice([60, 100]), rng.uniform(0.1, 0.4), False))
    return out


def test_the_fit_weighs_oc_and_similarity_and_meets_its_target_error() -> None:
    data = examples()
    in_domain = [e.similarity for e in data[:230]]  # the last 20 are out of domain
    fit = fit_decision(data, fitted_on="synthetic", in_domain_similarities=in_domain, novel_share=0.02)
    _, w_oc, _, w_similarity = fit.weights
    assert w_oc > 0 and w_similarity > 0
    figures = fit.figures
    assert figures["executed_wrong"] <= 0.01 * figures["executed"]
    # CS cannot tell the consistent novel errors from right plans; the fit can.
    assert figures["auroc_fitted"] > figures["auroc_cs"]
    assert fit.novelty_limit is not None and 0.4 < fit.novelty_limit < 0.75
    executed = [
        e
        for e in data
        if e.similarity >= fit.novelty_limit and 100 * fit.probability(e.oc, e.src, e.similarity) >= fit.threshold
    ]
    assert len(executed) == figures["executed"]


def test_the_novelty_limit_is_the_quantile_of_in_domain_requests() -> None:
    similarities = [s / 100 for s in range(1, 101)]
    assert novelty_limit(similarities, 0.05) == pytest.approx(0.05)
    assert novelty_limit(similarities, 0.0) is None
    assert novelty_limit([], 0.05) is None
    # Every plan wrong (an untrained model): the limit still comes from the requests.
    wrong = [FitExample(10, 50, s, False) for s in similarities]
    fit = fit_decision(wrong, fitted_on="x", in_domain_similarities=similarities, novel_share=0.05)
    assert fit.novelty_limit == pytest.approx(0.05)


def test_all_right_plans_still_fit() -> None:
    # A separable fit: the penalty keeps the weights finite and every plan runs.
    data = [FitExample(100, 100, 0.9, True), FitExample(86, 100, 0.8, True)]
    fit = fit_decision(data, fitted_on="tiny", novel_share=0.0)
    assert all(abs(w) < 100 for w in fit.weights)
    assert fit.figures["executed"] == 2


def test_no_plan_to_fit_is_one_line() -> None:
    with pytest.raises(MmfError, match=r"no plans to fit the decision on in dev\.jsonl"):
        fit_decision([], fitted_on="dev.jsonl")
