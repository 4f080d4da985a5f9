"""The one planning path: a trained model behind prompts, the decoding constraint and confidence.

``mmf plan``, ``mmf run``, ``mmf serve`` and ``mmf evaluate`` all plan through ``ModelPlanner``: the manager
asks ``plan`` with its memory and request; the evaluation asks ``plan_prompted`` with the prompts its test
cases spell, several requests per ``generate`` call.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import replace
from typing import TYPE_CHECKING

from mmframework.planner.plan import Plan
from mmframework.planning.outcome import PlanOutcome, PlanRequest, PromptedRequest
from mmframework.prompts import prompt_context, render_prompt

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.confidence.novelty import NoveltyIndex, Progress
    from mmframework.confidence.paraphrase import Paraphraser
    from mmframework.confidence.scorer import Confidence
    from mmframework.memory import MissionMemory
    from mmframework.planner.backend import PlannerModel


class ModelPlanner:
    """A trained ``PlannerModel`` as the manager and the evaluation plan with it: prompts, constraint, confidence.

    Args:
        vehicle: the vehicle (its operations, context hook, paraphrasers).
        model: the loaded planner model.
        paraphraser: command variants for confidence; default the spec's paraphraser.
        seed: paraphrase seed; each scored call that names no seed advances it, so repeated commands get
            fresh variants.
        novelty: the model's novelty index; None leaves ``similarity`` unknown.
    """

    def __init__(
        self,
        vehicle: Vehicle,
        model: PlannerModel,
        *,
        paraphraser: Paraphraser | None = None,
        seed: int = 0,
        novelty: NoveltyIndex | None = None,
    ) -> None:
        self.vehicle = vehicle
        self.spec = vehicle.spec
        self.model = model
        self._paraphraser = paraphraser
        self.seed = seed
        self.novelty = novelty
        self._similarity: dict[str, float] = {}

    @property
    def paraphraser(self) -> Paraphraser:
        """The paraphraser given, else the spec's, made at the first scored plan (an unscored run needs none)."""
        if self._paraphraser is None:
            from mmframework.confidence.paraphrase import make_paraphraser

            self._paraphraser = make_paraphraser(self.vehicle, self.model)
        return self._paraphraser

    def similarity(self, command: str) -> float | None:
        """Similarity of ``command`` to the training commands (each command embedded once)."""
        if self.novelty is None:
            return None
        if command not in self._similarity:
            self.measure_similarities([command])
        return self._similarity[command]

    def measure_similarities(self, commands: Sequence[str], *, progress: Progress | None = None) -> None:
        """Embed the commands not measured yet in one pass (a test set's commands before its plans)."""
        todo = [c for c in dict.fromkeys(commands) if c not in self._similarity]
        if self.novelty is None or not todo:
            return
        self._similarity.update(zip(todo, self.novelty.similarity(todo, progress=progress), strict=True))

    def known_tags(self) -> Sequence[str]:
        # Re-read at every call: a plugin's missions file may have gained a mission.
        return self.vehicle.tags()

    def _prompt(self, memory: MissionMemory, request: PlanRequest, command: str, tags: Sequence[str]) -> str:
        return render_prompt(
            self.spec,
            tags,
            prompt_context(self.vehicle, memory, command),
            command,
            kind=request.kind,
            clarification=request.clarification,
            failure=request.failure,
            repeat=request.repeat,
        )

    def plan(self, memory: MissionMemory, request: PlanRequest, *, score: bool) -> PlanOutcome:
        """Plan ``request`` over ``memory``; with ``score`` also its OC, SRC and CS."""
        from mmframework.confidence.paraphrase import normalise_command
        from mmframework.memory import MissionMemory

        started = time.perf_counter()
        # Whitespace collapsed at the model boundary: `mmf plan` and a session plan the same text.
        command = normalise_command(request.command)
        # One snapshot of the operations per request (a plugin's missions file may change meanwhile): the
        # plan's prompt, its variants' prompts, the constraint and the known tags all see the same tags.
        known_now = tuple(self.known_tags())
        snapshot = memory.as_dict()

        def prompt_for(variant: str) -> str:
            return self._prompt(MissionMemory(self.spec, snapshot), request, variant, known_now)

        prompted = PromptedRequest(command, self._prompt(memory, request, command, known_now), prompt_for)
        (outcome,) = self.plan_prompted([prompted], score=score, tags=known_now)
        return replace(outcome, seconds=time.perf_counter() - started)

    def plan_prompted(
        self,
        requests: Sequence[PromptedRequest],
        *,
        score: bool,
        tags: Sequence[str] | None = None,
        constrained: bool | None = None,
        seed: int | None = None,
    ) -> list[PlanOutcome]:
        """Plan requests whose prompts are built, together: one ``generate`` call, or the scorer's calls.

        Args:
            requests: The requests.
            score: Also compute OC, SRC and CS (the plans are then decoded in the scorer's batch).
            tags: A snapshot of ``known_tags()`` the caller took (its prompts were built with it).
            constrained: Overrides ``model.constrained_decoding``.
            seed: The paraphrase seed of this batch; None advances the planner's own.
        """
        if not requests:
            return []
        from mmframework.confidence.scorer import ConfidenceRequest, score_confidence_batch

        started = time.perf_counter()
        known_now = tuple(self.known_tags() if tags is None else tags)
        constraint = self.vehicle.constraint(constrained, tags=known_now)
        confidences: list[Confidence | None] = [None] * len(requests)
        if score:
            if seed is None:
                self.seed += 1
                seed = self.seed
            scored = score_confidence_batch(
                self.spec,
                self.model,
                [ConfidenceRequest(r.command, None, r.prompt_for, r.prompt) for r in requests],
                paraphraser=self.paraphraser,
                constraint=constraint,
                seed=seed,
            )
            confidences = list(scored)
            plans = [c.plan for c in scored]
        else:
            texts = self.model.generate([r.prompt for r in requests], constraint=constraint, temperature=0.0)
            plans = [Plan.parse(text) for text in texts]
        each = (time.perf_counter() - started) / len(requests)
        return [
            _outcome(r, plan, plan.unknown(known_now), conf, each, self.similarity(r.command))
            for r, plan, conf in zip(requests, plans, confidences, strict=True)
        ]


def _outcome(
    request: PromptedRequest,
    plan: Plan,
    unknown: tuple[str, ...],
    conf: Confidence | None,
    seconds: float,
    similarity: float | None,
) -> PlanOutcome:
    """The outcome of one request, with its scores when it was scored."""
    if conf is None:
        return PlanOutcome(request.prompt, plan, unknown, seconds=seconds, similarity=similarity)
    return PlanOutcome(
        request.prompt,
        plan,
        unknown,
        oc=conf.oc,
        src=conf.src,
        cs=conf.cs,
        seconds=seconds,
        details={
            "oc_variants": list(conf.oc_variants),
            "oc_plans": [p.text for p in conf.oc_plans],
            "src_variants": list(conf.src_variants),
            "src_answers": list(conf.src_answers),
        },
        similarity=similarity,
    )


__all__ = ["ModelPlanner"]
