"""Typed inputs of the prompt builders: frozen values, so a prompt is a pure function of them."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

PromptKind = Literal["classic", "clarification", "failure", "repeat"]
"""Prompt types that ask for a plan (self-reflection and paraphrase prompts ask for something else)."""

PROMPT_KINDS: tuple[PromptKind, ...] = ("classic", "clarification", "failure", "repeat")

PLAN_SEPARATOR = ", "
"""Separator between tags in a plan string, as the planner writes it."""


def plan_text(plan: Sequence[str] | str) -> str:
    """A plan as the planner writes it: tags joined by ``", "`` (a string is taken as already joined)."""
    return plan if isinstance(plan, str) else PLAN_SEPARATOR.join(plan)


@dataclass(frozen=True)
class Clarification:
    """The operator's answer to an uncertain plan (thesis eq. 5).

    Attributes:
        previous_response: the uncertain plan, as tags.
        text: what the operator answered: a confirmation or added information.
    """

    previous_response: tuple[str, ...]
    text: str

    def __init__(self, previous_response: Sequence[str], text: str) -> None:
        object.__setattr__(self, "previous_response", tuple(previous_response))
        object.__setattr__(self, "text", text)


@dataclass(frozen=True)
class FailureContext:
    """What the manager knows after a task failed (thesis eq. 7 and 6.5).

    Attributes:
        task: tag of the task that failed.
        events: mission events as sentences, in time order.
        remaining: tags still queued behind the failed task.
    """

    task: str
    events: tuple[str, ...]
    remaining: tuple[str, ...] = ()

    def __init__(self, task: str, events: Sequence[str], remaining: Sequence[str] = ()) -> None:
        object.__setattr__(self, "task", task)
        object.__setattr__(self, "events", tuple(events))
        object.__setattr__(self, "remaining", tuple(remaining))


@dataclass(frozen=True)
class RepeatAnswer:
    """The operator's answer when the plan repeats a completed task (thesis 6.5).

    Attributes:
        previous_response: the plan that matched an already completed task.
        text: the operator's answer to "repeat mission?".
    """

    previous_response: tuple[str, ...]
    text: str

    def __init__(self, previous_response: Sequence[str], text: str) -> None:
        object.__setattr__(self, "previous_response", tuple(previous_response))
        object.__setattr__(self, "text", text)
