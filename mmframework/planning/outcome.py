"""What a planner is asked and what it answers: the request, the planned outcome, the planner protocol."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from mmframework.prompts.inputs import Clarification, FailureContext, PromptKind, RepeatAnswer

if TYPE_CHECKING:
    from mmframework.confidence.decision import Decision
    from mmframework.memory import MissionMemory
    from mmframework.planner.plan import Plan


@dataclass(frozen=True)
class PlanRequest:
    """Everything a prompt is built from, besides the memory."""

    command: str
    kind: PromptKind = "classic"
    clarification: Clarification | None = None
    failure: FailureContext | None = None
    repeat: RepeatAnswer | None = None


@dataclass(frozen=True)
class PromptedRequest:
    """A request whose prompt is built: what the model reads, and how a variant command's prompt is built.

    Attributes:
        command: The operator's command (the paraphrasers' input and the novelty index's query).
        prompt: The full planning prompt.
        prompt_for: The planning prompt of a variant command (same memory and kind, context refiltered).
    """

    command: str
    prompt: str
    prompt_for: Callable[[str], str]


@dataclass(frozen=True)
class PlanOutcome:
    """A plan and what is known of its quality.

    Attributes:
        prompt: the prompt the planner saw.
        plan: the plan, parsed where it left the model.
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
    plan: Plan
    unknown_tags: tuple[str, ...] = ()
    oc: float | None = None
    src: float | None = None
    cs: float | None = None
    seconds: float = 0.0
    details: dict[str, Any] = field(default_factory=dict)
    similarity: float | None = None
    decision: Decision | None = None

    @property
    def text(self) -> str:
        """The plan's text (tags joined by ``", "``)."""
        return self.plan.text

    @property
    def tags(self) -> tuple[str, ...]:
        """The plan's tags."""
        return self.plan.tags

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


__all__ = ["PlanOutcome", "PlanRequest", "Planner", "PromptedRequest"]
