"""Run a planner over test examples: plans (constrained and free), loss, and confidence.

Plans go through the manager's ``ModelPlanner``: ``batch_size`` prompts per ``generate`` call, or with
confidence ``confidence_batch`` requests per scoring batch (their plans, all their OC plans, then all their
SRC answers).
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from mmframework.evaluation.metrics import ExampleResult
from mmframework.planner.plan import Plan

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.confidence.novelty import NoveltyIndex
    from mmframework.confidence.paraphrase import Paraphraser
    from mmframework.dataset import Case, Record
    from mmframework.planner.backend import PlannerModel
    from mmframework.planning import ModelPlanner, PlanOutcome, PromptedRequest

Progress = Callable[[str, int, int], None]
"""``(stage, done, total)`` after each batch of work."""

PROMPT_PROGRESS_EVERY = 1000
"""Cases between two updates of the prompts bar (a smaller set builds its prompts in a blink, with no bar)."""


@dataclass(frozen=True)
class EvalItem:
    """One example to evaluate.

    Attributes:
        prompt: The full prompt.
        target: The expected plan.
        batch_id: Its dataset batch.
        prompt_type: Prompt kind.
        command: The operator's command.
        context_dependent: Whether the right plan depends on memory.
        prompt_for: Rebuilds the prompt for a variant command (same memory and kind, context refiltered).
    """

    prompt: str
    target: str
    batch_id: str
    prompt_type: str
    command: str
    context_dependent: bool
    prompt_for: Callable[[str], str]


def items_from_records(vehicle: Vehicle, records: Sequence[Record]) -> list[EvalItem]:
    """Plan records of a built dataset as items (self-reflection records are left out)."""
    from mmframework.dataset import Case
    from mmframework.prompts import PROMPT_KINDS

    items = []
    for r in records:
        if r.prompt_type not in PROMPT_KINDS:
            continue
        case = Case(
            command=r.command,
            expected=Plan.parse(r.target).tags,
            memory=dict(r.memory),
            prompt_type=r.prompt_type,
            previous_response=r.previous_response,
            clarification=r.clarification,
            failure=r.failure,
            repeat=r.repeat,
        )
        items.append(
            EvalItem(
                r.prompt,
                r.target,
                r.batch_id,
                r.prompt_type,
                r.command,
                r.context_dependent,
                _prompt_for(vehicle, case),
            )
        )
    return items


def items_from_cases(vehicle: Vehicle, cases: Sequence[Case], *, progress: Progress | None = None) -> list[EvalItem]:
    """External test cases as items; batch and context dependence come from the spec's batch of the plan.

    A case that repeats an earlier one (same command, memory, kind and answers) reuses its prompt: a generated
    file of repeated lines builds each prompt once.

    Args:
        vehicle: The vehicle.
        cases: The cases.
        progress: Called as ``progress("prompts", done, total)`` every ``PROMPT_PROGRESS_EVERY`` cases, for
            ``PROMPT_PROGRESS_EVERY`` cases or more.
    """
    from mmframework.dataset import case_to_prompt
    from mmframework.dataset.batches import plan_batches

    batches = {b.plan: b for b in plan_batches(vehicle.spec)}
    built: dict[str, str] = {}
    shown = progress if len(cases) >= PROMPT_PROGRESS_EVERY else None
    if shown is not None:
        shown("prompts", 0, len(cases))
    items = []
    for done, case in enumerate(cases, start=1):
        batch = batches.get(tuple(case.expected))
        key = _case_key(case)
        if key not in built:
            built[key] = case_to_prompt(vehicle, case)
        items.append(
            EvalItem(
                built[key],
                Plan(tuple(case.expected)).text,
                batch.id if batch else "extra",
                case.prompt_type,
                case.command,
                batch.context_dependent if batch else False,
                _prompt_for(vehicle, case),
            )
        )
        if shown is not None and (done % PROMPT_PROGRESS_EVERY == 0 or done == len(cases)):
            shown("prompts", done, len(cases))
    return items


def _case_key(case: Case) -> str:
    """What a case's prompt is built from, as one string (its memory may hold lists: not hashable)."""
    failure = dataclasses.asdict(case.failure) if case.failure is not None else None
    fields = [case.command, dict(case.memory), case.prompt_type, case.previous_response, case.clarification]
    return json.dumps([*fields, failure, case.repeat], sort_keys=True, default=list)


def _prompt_for(vehicle: Vehicle, case: Case) -> Callable[[str], str]:
    from mmframework.dataset import case_to_prompt

    def build(command: str) -> str:
        return case_to_prompt(vehicle, dataclasses.replace(case, command=command))

    return build


def _chunks(n: int, size: int) -> list[range]:
    return [range(i, min(n, i + size)) for i in range(0, n, size)]


def _plan_all(
    planner: ModelPlanner,
    requests: Sequence[PromptedRequest],
    stage: str,
    progress: Progress | None,
    *,
    size: int,
    score: bool,
    constrained: bool | None,
    seed: int,
) -> list[PlanOutcome]:
    """``planner.plan_prompted`` over ``requests``, ``size`` per call, with a bar that shows from the start.

    Every batch has the same paraphrase seed, and the tags of one snapshot: an item's figures do not depend
    on its place in the set.
    """
    out: list[PlanOutcome] = []
    if progress and requests:
        progress(stage, 0, len(requests))
    tags = tuple(planner.known_tags())
    for chunk in _chunks(len(requests), size):
        batch = [requests[i] for i in chunk]
        out += planner.plan_prompted(batch, score=score, tags=tags, constrained=constrained, seed=seed)
        if progress:
            progress(stage, len(out), len(requests))
    return out


def evaluate_items(
    vehicle: Vehicle,
    planner: PlannerModel,
    items: Sequence[EvalItem],
    *,
    confidence: bool = True,
    unconstrained: bool = True,
    constrained: bool | None = None,
    paraphraser: Paraphraser | None = None,
    seed: int = 0,
    batch_size: int = 32,
    confidence_batch: int = 8,
    progress: Progress | None = None,
    novelty: NoveltyIndex | None = None,
) -> list[ExampleResult]:
    """Plan every item as the manager would (``ModelPlanner``), and plan it again with the constraint flipped.

    Args:
        vehicle: The vehicle.
        planner: Loaded planner.
        items: Examples.
        confidence: Compute OC, SRC and CS of each plan.
        unconstrained: Also plan with the opposite decoding of the main run, so invented tags can be
            compared with the constraint on and off.
        constrained: Overrides ``model.constrained_decoding`` for the main run.
        paraphraser: Overrides the spec's paraphraser.
        seed: Paraphraser seed (the same for every batch: an item's figures do not depend on its place).
        batch_size: Prompts per ``generate`` call of the comparison plans, of the main plans when unscored, and
            of the losses.
        confidence_batch: Requests per confidence scoring batch (their plans are decoded in it).
        progress: Called after each batch.
        novelty: The model's novelty index: each command's similarity to the training commands (each distinct
            command embedded once, before the plans); None measures none.
    """
    from mmframework.planning import ModelPlanner, PromptedRequest

    model_planner = ModelPlanner(vehicle, planner, paraphraser=paraphraser, seed=seed, novelty=novelty)
    requests = [PromptedRequest(item.command, item.prompt, item.prompt_for) for item in items]
    model_planner.measure_similarities([item.command for item in items], progress=progress)
    main_constrained = vehicle.constraint(constrained) is not None
    size = confidence_batch if confidence else batch_size
    planned = _plan_all(
        model_planner, requests, "plans", progress, size=size, score=confidence, constrained=constrained, seed=seed
    )
    predicted = [p.text for p in planned]
    other: list[str] | None = None
    if unconstrained:
        flip = not main_constrained
        flipped = _plan_all(
            model_planner,
            requests,
            "comparison plans",
            progress,
            size=batch_size,
            score=False,
            constrained=flip,
            seed=seed,
        )
        other = [p.text for p in flipped]
    on = predicted if main_constrained else other
    off = other if main_constrained else predicted
    n = len(items)
    losses: list[float | None] = [None] * n
    score = getattr(planner, "score", None)
    if callable(score):
        # Teacher-forced loss of the target: a measure of the model, not a plan.
        for chunk in _chunks(n, batch_size):
            values = score([items[i].prompt for i in chunk], [items[i].target for i in chunk])
            for i, value in zip(chunk, values, strict=True):
                losses[i] = float(value)
    return [
        ExampleResult(
            batch_id=item.batch_id,
            prompt_type=item.prompt_type,
            command=item.command,
            context_dependent=item.context_dependent,
            target=item.target,
            predicted=predicted[i],
            constrained_plan=on[i] if on is not None else None,
            unconstrained_plan=off[i] if off is not None else None,
            loss=losses[i],
            oc=planned[i].oc,
            src=planned[i].src,
            cs=planned[i].cs,
            similarity=planned[i].similarity,
        )
        for i, item in enumerate(items)
    ]


__all__ = ["EvalItem", "Progress", "evaluate_items", "items_from_cases", "items_from_records"]
