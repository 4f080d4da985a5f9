"""The planner as the manager sees it: a prompt request in, tags and a confidence score out."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from mmframework.prompts import prompt_context, render_prompt
from mmframework.prompts.inputs import Clarification, FailureContext, PromptKind, RepeatAnswer

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.confidence.decision import Decision
    from mmframework.confidence.novelty import NoveltyIndex
    from mmframework.confidence.paraphrase import Paraphraser
    from mmframework.memory import MissionMemory
    from mmframework.planner.backend import PlannerModel


@dataclass(frozen=True)
class PlanRequest:
    """Everything a prompt is built from, besides the memory."""

    command: str
    kind: PromptKind = "classic"
    clarification: Clarification | None = None
    failure: FailureContext | None = None
    repeat: RepeatAnswer | None = None


@dataclass(frozen=True)
class PlanOutcome:
    """A plan and what is known of its quality.

    Attributes:
        prompt: the prompt the planner saw.
        text: the raw output.
        tags: the output split on ", ".
        unknown_tags: tags that no operation declares (never executed).
        oc: Observed Consistency in percent (None when not scored).
        src: Self-reflection Certainty in percent.
        cs: confidence score in percent.
        seconds: planning plus scoring time.
        details: the confidence variants and their answers.
        similarity: nearest-neighbour similarity of the command to the training commands (None: no novelty index).
        decision: what the manager decided for this plan (set by the manager).
    """

    prompt: str
    text: str
    tags: tuple[str, ...]
    unknown_tags: tuple[str, ...] = ()
    oc: float | None = None
    src: float | None = None
    cs: float | None = None
    seconds: float = 0.0
    details: dict[str, Any] = field(default_factory=dict)
    similarity: float | None = None
    decision: Decision | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON form for the session log."""
        return {
            "prompt": self.prompt,
            "text": self.text,
            "tags": list(self.tags),
            "unknown_tags": list(self.unknown_tags),
            "oc": self.oc,
            "src": self.src,
            "cs": self.cs,
            "similarity": self.similarity,
            "decision": self.decision.as_dict() if self.decision is not None else None,
            "seconds": round(self.seconds, 4),
        }


class Planner(Protocol):
    """What the manager needs from a planner."""

    def plan(self, memory: MissionMemory, request: PlanRequest, *, score: bool) -> PlanOutcome:
        """Plan ``request`` over ``memory``; with ``score`` also compute OC, SRC and CS."""
        ...

    def known_tags(self) -> Sequence[str]:
        """Tags that may reach the executor."""
        ...


def split_plan(text: str) -> tuple[str, ...]:
    """Tags of a plan string, whitespace-trimmed, empty pieces dropped."""
    return tuple(t.strip() for t in text.split(",") if t.strip())


class ModelPlanner:
    """A trained ``PlannerModel`` behind the manager: prompt building, decoding constraint, confidence.

    Args:
        vehicle: the vehicle (its operations, context hook, paraphrasers).
        model: the loaded planner model.
        paraphraser: command variants for confidence; default the spec's paraphraser.
        seed: paraphrase seed; each call advances it so repeated commands get fresh variants.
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
        from mmframework.confidence.paraphrase import make_paraphraser

        self.vehicle = vehicle
        self.spec = vehicle.spec
        self.model = model
        self.paraphraser = paraphraser or make_paraphraser(vehicle, model)
        self.seed = seed
        self.novelty = novelty
        self._similarity: dict[str, float] = {}

    def similarity(self, command: str) -> float | None:
        """Similarity of ``command`` to the training commands (each command embedded once)."""
        if self.novelty is None:
            return None
        if command not in self._similarity:
            self._similarity[command] = self.novelty.similarity([command])[0]
        return self._similarity[command]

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
        import time

        from mmframework.confidence.paraphrase import normalise_command
        from mmframework.confidence.scorer import ConfidenceRequest, score_confidence_batch

        started = time.perf_counter()
        # Whitespace collapsed at the model boundary: `mmf plan` and a session plan the same text.
        command = normalise_command(request.command)
        # One snapshot of the operations per request (a plugin's missions file may change meanwhile): the
        # plan's prompt, its variants' prompts, the constraint and the known tags all see the same tags.
        known_now = self.known_tags()
        prompt = self._prompt(memory, request, command, known_now)
        constraint = self.vehicle.constraint(tags=known_now)
        conf = None
        if not score:
            text = self.model.generate([prompt], constraint=constraint, temperature=0.0)[0].strip()
        else:
            self.seed += 1
            snapshot = memory.as_dict()

            def prompt_for(command: str) -> str:
                from mmframework.memory import MissionMemory

                return self._prompt(MissionMemory(self.spec, snapshot), request, command, known_now)

            # The plan is decoded in the OC variants' batch when OC plans are greedy: two calls instead of three.
            (conf,) = score_confidence_batch(
                self.spec,
                self.model,
                [ConfidenceRequest(command, None, prompt_for, prompt)],
                paraphraser=self.paraphraser,
                constraint=constraint,
                seed=self.seed,
            )
            text = conf.plan.strip()
        tags = split_plan(text)
        known = set(known_now)
        unknown = tuple(t for t in tags if t not in known)
        similarity = self.similarity(command)
        if conf is None:
            return PlanOutcome(
                prompt, text, tags, unknown, seconds=time.perf_counter() - started, similarity=similarity
            )
        return PlanOutcome(
            prompt,
            text,
            tags,
            unknown,
            oc=conf.oc,
            src=conf.src,
            cs=conf.cs,
            seconds=time.perf_counter() - started,
            details={
                "oc_variants": list(conf.oc_variants),
                "oc_plans": list(conf.oc_plans),
                "src_variants": list(conf.src_variants),
                "src_answers": list(conf.src_answers),
            },
            similarity=similarity,
        )
