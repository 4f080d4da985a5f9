"""Confidence of a plan (thesis 4.4): paraphrase, re-plan, self-reflect, combine.

Every variant of a request is generated in one batch: one ``generate`` call for the Observed
Consistency plans (and the plan itself, when it is not made yet) and one for all Self-reflection
answers, so a plan with full confidence costs two calls (plus one per variant set with the ``model``
paraphraser, and one for the plan when ``confidence.oc_plan_temperature`` samples the OC plans).
Repeated prompts in a batch are decoded once (decoding is greedy, so they give the same output),
unless the OC plans are sampled. ``score_confidence_batch`` scores many requests in the same two calls.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Any

from mmframework.confidence.paraphrase import Paraphraser, make_paraphraser
from mmframework.confidence.scores import (
    confidence_score,
    observed_consistency,
    parse_reflection,
    self_reflection_certainty,
)
from mmframework.planner.backend import DEFAULT_ANSWER_OPTIONS, OneOf, OutputConstraint
from mmframework.planner.plan import Plan

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.memory import MissionMemory
    from mmframework.planner.backend import PlannerModel
    from mmframework.spec.models import VehicleSpec

PromptForCommand = Callable[[str], str]
"""Builds the full planning prompt for a (variant) command, with the context refiltered for it."""


@dataclass(frozen=True)
class Confidence:
    """How much to trust one plan.

    Attributes:
        oc: Observed Consistency, percent of variant plans equal to the plan.
        src: Self-reflection Certainty, mean answer in percent.
        cs: Confidence score ``beta*oc + (1-beta)*src``.
        beta: Weight of OC in CS.
        threshold: The spec's CS threshold (what the manager does is ``confidence.decision.decide``'s verdict).
        plan: The plan that was scored.
        oc_variants: Commands re-planned for OC.
        oc_plans: The plan of each OC variant.
        src_variants: Commands of the self-reflection prompts.
        src_answers: The model's raw self-reflection answers.
        src_certainties: Each answer read as 1.0, 0.5 or 0.0 (unparseable: 0.5).
        seconds: Wall time of the scoring (shared evenly in a batch).
    """

    oc: float
    src: float
    cs: float
    beta: float
    threshold: float
    plan: Plan
    oc_variants: tuple[str, ...] = ()
    oc_plans: tuple[Plan, ...] = ()
    src_variants: tuple[str, ...] = ()
    src_answers: tuple[str, ...] = ()
    src_certainties: tuple[float, ...] = ()
    seconds: float = 0.0

    def as_dict(self) -> dict[str, Any]:
        """A JSON-ready dictionary (plans as their text)."""
        return asdict(self) | {"plan": self.plan.text, "oc_plans": [p.text for p in self.oc_plans]}


@dataclass(frozen=True)
class ConfidenceRequest:
    """One plan to score.

    Attributes:
        command: The operator's command.
        plan: The plan generated for it; None: decoded from ``prompt`` in the same call as the OC plans
            (the manager's plan with confidence: one call fewer).
        prompt_for: Builds the planning prompt of a variant command (same memory, same prompt kind).
        prompt: The prompt that produced ``plan``, when known: a variant with the same prompt reuses
            the plan instead of decoding it again. Required when ``plan`` is None.
    """

    command: str
    plan: Plan | None
    prompt_for: PromptForCommand
    prompt: str | None = None


def classic_prompt_for(vehicle: Vehicle, memory: MissionMemory) -> PromptForCommand:
    """A ``PromptForCommand`` building classic prompts over ``memory`` with ``build_prompt``."""
    from mmframework.prompts import build_prompt

    def prompt_for(command: str) -> str:
        return build_prompt(vehicle, memory, command, kind="classic")

    return prompt_for


def reflection_prompt(spec: VehicleSpec, base_prompt: str, plan: str) -> str:
    """The self-reflection request of thesis 4.4 appended to ``base_prompt``."""
    from mmframework.prompts import self_reflection_prompt

    return self_reflection_prompt(base_prompt, plan, spec=spec)


def _generate_unique(
    planner: PlannerModel, prompts: Sequence[str], constraint: OutputConstraint | None, known: dict[str, str]
) -> list[str]:
    """Greedy outputs of ``prompts`` in one call, decoding each distinct prompt not in ``known`` once.

    Greedy decoding is deterministic, so a repeated variant (short commands have few paraphrases) or
    a variant equal to the original command needs no second decoding.
    """
    todo = [p for p in dict.fromkeys(prompts) if p not in known]
    outputs = dict(known)
    if todo:
        outputs.update(zip(todo, planner.generate(todo, constraint=constraint, temperature=0.0), strict=True))
    return [outputs[p] for p in prompts]


def _plan_prompt(request: ConfidenceRequest) -> str:
    if request.prompt is None:
        raise ValueError(f"a request without a plan needs its prompt: {request.command!r}")
    return request.prompt


def score_confidence_batch(
    spec: VehicleSpec,
    planner: PlannerModel,
    requests: Sequence[ConfidenceRequest],
    *,
    paraphraser: Paraphraser,
    constraint: OutputConstraint | None,
    seed: int = 0,
    answer_options: Sequence[str] = DEFAULT_ANSWER_OPTIONS,
) -> list[Confidence]:
    """Score many plans with two ``generate`` calls in all (OC plans with the plans not yet made, then SRC answers).

    Args:
        spec: Vehicle spec; its ``confidence`` section sets counts, temperatures, beta, threshold.
        planner: The loaded planner.
        requests: Plans to score.
        paraphraser: Makes the command variants.
        constraint: Decoding constraint of the OC plans (that of the original plan); when it is
            None the SRC answers are decoded freely too.
        seed: Seed of the paraphraser (OC uses ``seed``, SRC ``seed + 1``).
        answer_options: Allowed self-reflection answers under constrained decoding.

    Returns:
        One ``Confidence`` per request, in order.
    """
    if not requests:
        return []
    started = time.perf_counter()
    conf = spec.confidence
    oc_variants = [
        paraphraser.paraphrase(r.command, conf.n_oc, temperature=conf.oc_temperature, seed=seed) for r in requests
    ]
    src_variants = [
        paraphraser.paraphrase(r.command, conf.n_src, temperature=conf.src_temperature, seed=seed + 1) for r in requests
    ]
    oc_prompts = [r.prompt_for(v) for r, vs in zip(requests, oc_variants, strict=True) for v in vs]
    plan_prompts = [_plan_prompt(r) for r in requests if r.plan is None]
    if conf.oc_plan_temperature > 0:
        # Sampled plans: a repeated variant is a fresh draw, so every prompt is decoded; the plans are greedy.
        decoded = _generate_unique(planner, plan_prompts, constraint, {})
        oc_plans = planner.generate(
            oc_prompts, constraint=constraint, temperature=conf.oc_plan_temperature, seed=seed + 2
        )
    else:
        known = {r.prompt: r.plan.text for r in requests if r.prompt is not None and r.plan is not None}
        outputs = _generate_unique(planner, [*plan_prompts, *oc_prompts], constraint, known)
        decoded, oc_plans = outputs[: len(plan_prompts)], outputs[len(plan_prompts) :]
    # Parsed once, where the answers leave the model: OC compares tags, SRC shows the plan's canonical text.
    found = iter([Plan.parse(text) for text in decoded])
    plans = [r.plan if r.plan is not None else next(found) for r in requests]
    variant_plans_all = [Plan.parse(text) for text in oc_plans]
    src_prompts = [
        reflection_prompt(spec, r.prompt_for(v), plan.text)
        for r, plan, vs in zip(requests, plans, src_variants, strict=True)
        for v in vs
    ]
    answer_constraint = OneOf(answer_options) if constraint is not None else None
    answers = _generate_unique(planner, src_prompts, answer_constraint, {})
    each = (time.perf_counter() - started) / len(requests)
    results = []
    oc_at = src_at = 0
    for plan, ocv, srcv in zip(plans, oc_variants, src_variants, strict=True):
        variant_plans = tuple(variant_plans_all[oc_at : oc_at + len(ocv)])
        replies = tuple(answers[src_at : src_at + len(srcv)])
        oc_at += len(ocv)
        src_at += len(srcv)
        oc = observed_consistency(plan, variant_plans)
        src = self_reflection_certainty(replies)
        cs = confidence_score(oc, src, conf.beta)
        results.append(
            Confidence(
                oc=oc,
                src=src,
                cs=cs,
                beta=conf.beta,
                threshold=conf.threshold,
                plan=plan,
                oc_variants=tuple(ocv),
                oc_plans=variant_plans,
                src_variants=tuple(srcv),
                src_answers=replies,
                src_certainties=tuple(parse_reflection(a) for a in replies),
                seconds=each,
            )
        )
    return results


def score_confidence(
    vehicle: Vehicle,
    planner: PlannerModel,
    memory: MissionMemory,
    command: str,
    plan: Plan,
    *,
    seed: int = 0,
    paraphraser: Paraphraser | None = None,
    constrained: bool | None = None,
    prompt_for: PromptForCommand | None = None,
) -> Confidence:
    """OC, SRC and CS of ``plan`` for ``command`` under ``memory``; two ``generate`` calls.

    Args:
        vehicle: The vehicle (spec, paraphrasers, operations, context hook).
        planner: Loaded planner.
        memory: Mission memory the plan was made with; every variant's context is refiltered from it.
        command: The operator's command.
        plan: The plan to score.
        seed: Paraphraser seed; same seed, same variants.
        paraphraser: Overrides the spec's ``confidence.paraphraser``.
        constrained: Overrides ``model.constrained_decoding``.
        prompt_for: Overrides how a variant's prompt is built (default: classic ``build_prompt``).

    Returns:
        The scores, the variants and the model's answers.
    """
    chosen = paraphraser or make_paraphraser(vehicle, planner)
    request = ConfidenceRequest(command, plan, prompt_for or classic_prompt_for(vehicle, memory))
    return score_confidence_batch(
        vehicle.spec, planner, [request], paraphraser=chosen, constraint=vehicle.constraint(constrained), seed=seed
    )[0]


__all__ = [
    "Confidence",
    "ConfidenceRequest",
    "PromptForCommand",
    "classic_prompt_for",
    "reflection_prompt",
    "score_confidence",
    "score_confidence_batch",
]
