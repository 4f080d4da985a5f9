"""The manager's decision on a plan: ``execute``, ``clarify`` or ``skip``, with its reasons.

One rule, used by the manager before it runs a plan and by the evaluation when it counts confident
errors: there is no second copy. Pure (no torch, no numpy).

Two schemes score a plan (``confidence.decision``):

- ``thesis``: CS = beta*OC + (1-beta)*SRC against ``confidence.threshold`` (thesis 4.4), and, when the spec
  sets ``confidence.novelty_limit``, a request less similar than that to every training command asks; without
  a limit novelty is reported but decides nothing, so the thesis's numbers can be reproduced.
- ``fitted``: a logistic calibration of OC, SRC and novelty fitted on validation or development
  data (``mmf calibrate``, ``fitting.py``), its own threshold, and a novelty limit below which a
  request is too far from the training commands to run without asking.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from mmframework.confidence.scores import confidence_score
from mmframework.errors import MmfError
from mmframework.fileio import write_json_atomic

if TYPE_CHECKING:
    from mmframework.spec.models import VehicleSpec

Action = Literal["execute", "clarify", "skip"]
Scheme = Literal["thesis", "fitted"]
DECISION_FILE = "decision.json"
"""The fitted decision of a model, in its model folder (written by ``mmf calibrate``)."""
NOVELTY_LIMIT_FILE = "novelty_limit.json"
"""The novelty limit fitted for the thesis scheme, in its model folder (``mmf train``, ``mmf calibrate``)."""

FEATURES = ("oc", "src", "similarity")
"""Inputs of the fitted logistic, in order: OC and SRC as shares (0-1), nearest-neighbour similarity."""


@dataclass(frozen=True)
class Reason:
    """Why a decision was taken: a stable ``code`` for machines and a sentence for the operator."""

    code: str
    text: str


@dataclass(frozen=True)
class FittedDecision:
    """A logistic calibration of OC, SRC and novelty, with the threshold and limit chosen on its data.

    Attributes:
        weights: Bias, then one weight per name in ``FEATURES``.
        threshold: Decision score (percent, the fitted probability of a right plan) below which to ask.
        novelty_limit: Nearest-neighbour similarity below which a request is novel (asks); None: no limit.
        fitted_on: Where the fitting examples came from.
        examples: Fitting examples used (plans that would run: not skip, no unknown tag).
        target_error: The error rate of executed plans the threshold was chosen for.
        figures: What the fit achieves on its own data (for the report and ``mmf calibrate``).
    """

    weights: tuple[float, ...]
    threshold: float
    novelty_limit: float | None
    fitted_on: str
    examples: int
    target_error: float
    figures: dict[str, Any] = field(default_factory=dict)

    def probability(self, oc: float, src: float, similarity: float | None) -> float:
        """Fitted probability (0-1) that the plan is right; an unknown similarity counts as 1 (seen)."""
        x = (oc / 100.0, src / 100.0, 1.0 if similarity is None else similarity)
        z = self.weights[0] + sum(w * v for w, v in zip(self.weights[1:], x, strict=True))
        return 1.0 / (1.0 + math.exp(-max(-60.0, min(60.0, z))))

    def save(self, directory: Path) -> Path:
        """Write ``decision.json`` into a model folder (atomic)."""
        path = directory / DECISION_FILE
        write_json_atomic(path, {"scheme": "fitted", "features": list(FEATURES), **asdict(self)})
        return path

    @classmethod
    def load(cls, directory: Path) -> FittedDecision | None:
        """The fitted decision of a model folder, or None when it has none."""
        path = directory / DECISION_FILE
        if not path.is_file():
            return None
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            if data.get("features") != list(FEATURES):
                msg = f"features {data.get('features')} are not {list(FEATURES)}"
                raise ValueError(msg)
            return cls(
                weights=tuple(float(w) for w in data["weights"]),
                threshold=float(data["threshold"]),
                novelty_limit=None if data["novelty_limit"] is None else float(data["novelty_limit"]),
                fitted_on=str(data["fitted_on"]),
                examples=int(data["examples"]),
                target_error=float(data["target_error"]),
                figures=dict(data.get("figures", {})),
            )
        except (OSError, ValueError, KeyError, TypeError) as exc:
            msg = f"{path}: not a fitted decision ({exc}); run `mmf calibrate` again"
            raise MmfError(msg) from None


@dataclass(frozen=True)
class DecisionPolicy:
    """Everything the decision depends on besides the plan.

    Attributes:
        scheme: ``thesis`` (CS against ``threshold``) or ``fitted`` (``fitted`` against its threshold).
        beta: Weight of OC in CS (thesis scheme).
        threshold: Decision score below which to ask (CS for thesis, percent probability for fitted).
        skip_tag: The tag that does nothing.
        confirm_tags: Operations that always ask the operator before they run.
        fitted: The fitted calibration (fitted scheme).
        novelty_limit: Similarity below which a request is novel; None decides nothing on novelty.
    """

    scheme: Scheme
    beta: float
    threshold: float
    skip_tag: str
    confirm_tags: frozenset[str] = frozenset()
    fitted: FittedDecision | None = None
    novelty_limit: float | None = None

    def score(self, oc: float, src: float, similarity: float | None) -> float:
        """The decision score in percent: CS (thesis) or the fitted probability of a right plan."""
        if self.scheme == "fitted" and self.fitted is not None:
            return 100.0 * self.fitted.probability(oc, src, similarity)
        return confidence_score(oc, src, self.beta)

    def with_threshold(self, threshold: float) -> DecisionPolicy:
        """The same policy asking below another threshold (for risk-coverage sweeps)."""
        return replace(self, threshold=threshold)

    def describe(self) -> dict[str, Any]:
        """JSON form for reports: scheme, threshold, novelty limit and where a fit came from."""
        data: dict[str, Any] = {
            "scheme": self.scheme,
            "threshold": self.threshold,
            "novelty_limit": self.novelty_limit,
            "confirm_tags": sorted(self.confirm_tags),
        }
        if self.scheme == "thesis":
            data["beta"] = self.beta
        if self.fitted is not None:
            data["fitted_on"] = self.fitted.fitted_on
            data["weights"] = dict(zip(("bias", *FEATURES), self.fitted.weights, strict=True))
        return data


def thesis_policy(spec: VehicleSpec) -> DecisionPolicy:
    """The thesis's scheme with the spec's beta and threshold (whatever ``confidence.decision`` says).

    A novelty limit the spec gives as a number joins it; without one it is the thesis's own rule, CS against
    the threshold alone (a ``fitted`` limit is read from the model folder by ``policy_for``).
    """
    given = spec.confidence.novelty_limit
    return DecisionPolicy(
        scheme="thesis",
        beta=spec.confidence.beta,
        threshold=spec.confidence.threshold,
        skip_tag=spec.manager.skip_tag,
        confirm_tags=frozenset(op.tag for op in spec.operations if op.confirm),
        novelty_limit=given if isinstance(given, float) else None,
    )


@dataclass(frozen=True)
class NoveltyLimit:
    """A novelty limit fitted on development requests and stored with the model (``novelty_limit.json``).

    Attributes:
        limit: Similarity below which a request asks.
        share: The share of in-domain requests it was fitted to send to clarification.
        fitted_on: The development set files it was fitted on.
        figures: What it does to them (in-domain and out-of-domain requests, and how many of each ask).
    """

    limit: float
    share: float
    fitted_on: tuple[str, ...]
    figures: dict[str, int] = field(default_factory=dict)

    def save(self, directory: Path) -> Path:
        """Write ``novelty_limit.json`` into a model folder (atomic)."""
        path = directory / NOVELTY_LIMIT_FILE
        write_json_atomic(path, {**asdict(self), "fitted_on": list(self.fitted_on)})
        return path

    @classmethod
    def load(cls, directory: Path) -> NoveltyLimit | None:
        """The stored limit of a model folder, or None when it has none."""
        path = directory / NOVELTY_LIMIT_FILE
        if not path.is_file():
            return None
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            return cls(
                float(data["limit"]),
                float(data["share"]),
                tuple(str(f) for f in data["fitted_on"]),
                {str(k): int(v) for k, v in data.get("figures", {}).items()},
            )
        except (OSError, ValueError, KeyError, TypeError) as exc:
            msg = f"{path}: not a novelty limit ({exc}); run `mmf calibrate --novelty-only` again"
            raise MmfError(msg) from None


def policy_for(spec: VehicleSpec, model_dir: Path | None) -> DecisionPolicy:
    """The policy the spec selects; the fitted scheme reads ``decision.json`` from ``model_dir``.

    A ``fitted`` novelty limit under the thesis scheme is read from ``novelty_limit.json`` there.

    Raises:
        MmfError: The spec selects the fitted scheme, or a fitted novelty limit, and the model has none.
    """
    base = thesis_policy(spec)
    if spec.confidence.decision == "thesis":
        if spec.confidence.novelty_limit != "fitted":
            return base
        stored = NoveltyLimit.load(model_dir) if model_dir is not None else None
        if stored is None:
            where = f"in {model_dir}" if model_dir is not None else "for a model given without its folder"
            msg = (
                f"confidence.novelty_limit is 'fitted' but there is no fitted novelty limit {where}: "
                f"run `mmf calibrate {spec.vehicle.name} --novelty-only` (or `mmf train` a new model)"
            )
            raise MmfError(msg)
        return replace(base, novelty_limit=stored.limit)
    fitted = FittedDecision.load(model_dir) if model_dir is not None else None
    if fitted is None:
        where = f"in {model_dir}" if model_dir is not None else "for a model given without its folder"
        msg = (
            f"confidence.decision is 'fitted' but there is no fitted decision {where}: "
            f"run `mmf calibrate {spec.vehicle.name}` (or set confidence.decision: thesis)"
        )
        raise MmfError(msg)
    return replace(base, scheme="fitted", threshold=fitted.threshold, fitted=fitted, novelty_limit=fitted.novelty_limit)


@dataclass(frozen=True)
class Decision:
    """What the manager does with one plan.

    Attributes:
        action: ``execute``, ``clarify`` (ask the operator first) or ``skip`` (the plan is the skip tag).
        reasons: Why; empty for a confident plan with nothing to ask.
        score: Decision score in percent (None when the plan was not scored).
        threshold: The score below which the policy asks.
        similarity: Nearest-neighbour similarity of the command to the training commands (None: unknown).
        confirm: Tags of the plan that ask the operator again right before they run.
        scheme: The scheme that scored the plan.
    """

    action: Action
    reasons: tuple[Reason, ...]
    score: float | None
    threshold: float
    similarity: float | None
    confirm: tuple[str, ...]
    scheme: Scheme

    def as_dict(self) -> dict[str, Any]:
        """JSON form: the action, reason codes and sentences, the score and what it was held against."""
        return {
            "action": self.action,
            "reasons": [asdict(r) for r in self.reasons],
            "score": self.score,
            "threshold": self.threshold,
            "similarity": self.similarity,
            "confirm": list(self.confirm),
            "scheme": self.scheme,
        }

    def explain(self) -> str:
        """The reasons as one clause for a question ("confidence 42 below 50; novel request ...")."""
        return "; ".join(r.text for r in self.reasons)


def decide(
    tags: Sequence[str],
    unknown_tags: Sequence[str],
    policy: DecisionPolicy,
    *,
    oc: float | None = None,
    src: float | None = None,
    similarity: float | None = None,
) -> Decision:
    """Decide what to do with a plan.

    An empty plan or one with undeclared tags asks; a plan of only the skip tag is skipped; otherwise
    the plan asks when its score is below the threshold or its command is novel, and runs when
    neither holds. Operations declared ``confirm`` ask again before they run, even in a plan that runs.

    Args:
        tags: The plan's tags.
        unknown_tags: Tags no operation declares.
        policy: Scheme, threshold, novelty limit, skip tag, confirm-always operations.
        oc: Observed Consistency (percent); None when the plan was not scored.
        src: Self-reflection Certainty (percent); None when the plan was not scored.
        similarity: Nearest-neighbour similarity of the command to the training commands.
    """
    score = None if oc is None or src is None else policy.score(oc, src, similarity)
    confirm = tuple(dict.fromkeys(t for t in tags if t in policy.confirm_tags))

    def decision(action: Action, *reasons: Reason) -> Decision:
        return Decision(action, reasons, score, policy.threshold, similarity, confirm, policy.scheme)

    if not tags:
        return decision("clarify", Reason("empty_plan", "empty plan"))
    if unknown_tags:
        return decision("clarify", Reason("unknown_tags", f"unknown tags {', '.join(unknown_tags)}"))
    if all(t == policy.skip_tag for t in tags):
        return decision("skip", Reason("skip_plan", "the plan is skip: nothing to run"))
    reasons: list[Reason] = []
    if score is not None and score < policy.threshold:
        name = "confidence" if policy.scheme == "thesis" else "decision score"
        reasons.append(Reason("low_confidence", f"{name} {score:.0f}% below {policy.threshold:.3g}%"))
    if policy.novelty_limit is not None and similarity is not None and similarity < policy.novelty_limit:
        reasons.append(
            Reason(
                "novel_request",
                f"unlike anything trained on (similarity {similarity:.2f} below {policy.novelty_limit:.2f})",
            )
        )
    if reasons:
        return decision("clarify", *reasons)
    if score is None:
        reasons.append(Reason("not_scored", "confidence not computed"))
    if confirm:
        reasons.append(Reason("confirm_always", f"{', '.join(confirm)} always asks before it runs"))
    return decision("execute", *reasons)


__all__ = [
    "DECISION_FILE",
    "FEATURES",
    "NOVELTY_LIMIT_FILE",
    "Action",
    "Decision",
    "DecisionPolicy",
    "FittedDecision",
    "NoveltyLimit",
    "Reason",
    "Scheme",
    "decide",
    "policy_for",
    "thesis_policy",
]
