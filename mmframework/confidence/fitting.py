"""Fit the decision on validation or development data: a logistic calibration of OC, SRC and novelty.

Plain numpy (Newton's method on the L2-regularised log-likelihood): a three-feature logistic needs no
new dependency. The threshold is the lowest decision score whose executed plans are wrong at most
``target_error`` of the time on the fitting data (``calibration.suggest_threshold``); the novelty
limit is the similarity below which only ``novel_share`` of the in-domain fitting requests fall. The
limit is a property of requests, not of plans: it bounds how often an in-domain request asks because it
is unlike the training commands, however good or bad the model is.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from mmframework.confidence.calibration import auroc, suggest_threshold
from mmframework.confidence.decision import FittedDecision, NoveltyLimit
from mmframework.confidence.scores import confidence_score
from mmframework.errors import MmfError

if TYPE_CHECKING:
    from mmframework.confidence.novelty import NoveltyIndex

DEFAULT_TARGET_ERROR = 0.01
DEFAULT_NOVEL_SHARE = 0.02
_L2 = 0.1  # keeps the weights finite when the fitting plans are all right (a separable fit)


@dataclass(frozen=True)
class FitExample:
    """One fitting example: a plan that would run (not skip, no unknown tag), its signals and its truth."""

    oc: float
    src: float
    similarity: float
    correct: bool


def features(examples: Sequence[FitExample]) -> npt.NDArray[np.float64]:
    """The design matrix: a column of ones, then OC and SRC as shares and the similarity."""
    rows = [(1.0, e.oc / 100.0, e.src / 100.0, e.similarity) for e in examples]
    return np.asarray(rows, dtype=np.float64).reshape(len(examples), 4)


def fit_logistic(x: npt.NDArray[np.float64], y: npt.NDArray[np.float64], l2: float = _L2) -> npt.NDArray[np.float64]:
    """Weights of ``P(y=1) = sigmoid(x @ w)``; the first column is the (unpenalised) bias."""
    weights = np.zeros(x.shape[1])
    penalty = np.full(x.shape[1], l2)
    penalty[0] = 1e-6
    for _ in range(100):
        p = 1.0 / (1.0 + np.exp(-np.clip(x @ weights, -60, 60)))
        gradient = x.T @ (p - y) + penalty * weights
        hessian = (x * (p * (1 - p))[:, None]).T @ x + np.diag(penalty)
        step = np.linalg.solve(hessian, gradient)
        weights -= step
        if float(np.abs(step).max()) < 1e-8:
            break
    return weights


def novelty_limit(in_domain_similarities: Sequence[float], novel_share: float) -> float | None:
    """The similarity below which ``novel_share`` of the in-domain requests lie (None: none, or share 0)."""
    if not in_domain_similarities or novel_share <= 0:
        return None
    return float(np.quantile(np.asarray(in_domain_similarities, dtype=np.float64), novel_share, method="lower"))


def fit_decision(
    examples: Sequence[FitExample],
    *,
    fitted_on: str,
    in_domain_similarities: Sequence[float] | None = None,
    target_error: float = DEFAULT_TARGET_ERROR,
    novel_share: float = DEFAULT_NOVEL_SHARE,
    beta: float = 0.8,
) -> FittedDecision:
    """Fit the logistic, then the novelty limit, then the threshold, on ``examples``.

    Args:
        examples: Plans that would run, with their OC, SRC, similarity and whether each is right.
        fitted_on: Where the examples came from (stored with the fit).
        in_domain_similarities: Similarity of every in-domain fitting request (expected plan not skip),
            whatever its plan; None takes those of ``examples``.
        target_error: The share of wrong plans among executed ones the threshold must not exceed.
        novel_share: The share of in-domain requests the novelty limit may send to clarification.
        beta: The thesis's beta, for the CS AUROC the fit is compared with.

    Raises:
        MmfError: With no examples.
    """
    if not examples:
        msg = f"no plans to fit the decision on in {fitted_on} (every plan was skip or had unknown tags)"
        raise MmfError(msg)
    x = features(examples)
    y = np.asarray([e.correct for e in examples], dtype=np.float64)
    weights = fit_logistic(x, y)
    similarities = [e.similarity for e in examples] if in_domain_similarities is None else in_domain_similarities
    limit = novelty_limit(similarities, novel_share)
    draft = FittedDecision(tuple(float(w) for w in weights), 0.0, limit, fitted_on, len(examples), target_error)
    scores = [100.0 * draft.probability(e.oc, e.src, e.similarity) for e in examples]
    labels = [e.correct for e in examples]
    kept = [i for i, e in enumerate(examples) if limit is None or e.similarity >= limit]
    chosen = suggest_threshold([scores[i] for i in kept], [labels[i] for i in kept], target_error) if kept else None
    threshold = chosen.threshold if chosen is not None else 100.0
    executed = {i for i in kept if scores[i] >= threshold}
    cs = [confidence_score(e.oc, e.src, beta) for e in examples]
    figures = {
        "share_correct": float(y.mean()),
        "auroc_fitted": auroc(scores, labels),
        "auroc_cs": auroc(cs, labels),
        "auroc_similarity": auroc([e.similarity for e in examples], labels),
        "executed": len(executed),
        "executed_wrong": sum(not labels[i] for i in executed),
        "right_sent_to_clarification": sum(labels[i] for i in range(len(examples)) if i not in executed),
    }
    return FittedDecision(draft.weights, threshold, limit, fitted_on, len(examples), target_error, figures)


def fit_novelty_limit(
    cases: Sequence[tuple[str, Sequence[str]]],
    novelty: NoveltyIndex,
    skip_tag: str,
    novel_share: float,
    *,
    fitted_on: Sequence[str],
) -> NoveltyLimit | None:
    """The novelty limit below which ``novel_share`` of the in-domain requests of ``cases`` lie (None: none).

    ``cases`` are (command, expected tags) pairs; a case expecting only the skip tag is out of domain.

    It needs no planning: novelty is a property of the request and the training commands. The figures count
    the in-domain and out-of-domain requests of the same cases, and how many of each the limit asks.
    """
    similarities = novelty.similarity([command for command, _ in cases])
    ood = [all(t == skip_tag for t in expected) for _, expected in cases]
    inside = [s for s, out in zip(similarities, ood, strict=True) if not out]
    outside = [s for s, out in zip(similarities, ood, strict=True) if out]
    limit = novelty_limit(inside, novel_share)
    if limit is None:
        return None
    figures = {
        "in_domain": len(inside),
        "in_domain_asked": sum(s < limit for s in inside),
        "out_of_domain": len(outside),
        "out_of_domain_asked": sum(s < limit for s in outside),
    }
    return NoveltyLimit(round(limit, 4), novel_share, tuple(fitted_on), figures)


__all__ = [
    "DEFAULT_NOVEL_SHARE",
    "DEFAULT_TARGET_ERROR",
    "FitExample",
    "features",
    "fit_decision",
    "fit_logistic",
    "fit_novelty_limit",
]
