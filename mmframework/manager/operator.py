"""The operator side of the dialogue: questions the manager asks and who answers them."""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Literal, Protocol

from mmframework.errors import MmfError

QuestionKind = Literal["clarify", "repeat", "rephrase", "confirm", "unknown_outcome"]

_YES = {
    "y",
    "yes",
    "yeah",
    "yep",
    "sure",
    "ok",
    "okay",
    "confirm",
    "confirmed",
    "repeat",
    "repeat it",
    "do it again",
    "go ahead",
    "correct",
    "right",
    "affirmative",
}


@dataclass(frozen=True)
class Question:
    """What the manager asks.

    Attributes:
        kind: ``clarify`` (the decision asks: low confidence, novel request, unknown tags), ``repeat`` (task
            already completed), ``rephrase`` (rounds used up), ``confirm`` (a confirm-always operation) or
            ``unknown_outcome`` (a task over a link may still run on the vehicle: re-plan anyway?).
        text: the question as shown to the operator.
        plan: the plan in question.
        confidence: its confidence score, when known.
    """

    kind: QuestionKind
    text: str
    plan: tuple[str, ...] = ()
    confidence: float | None = None


class Operator(Protocol):
    """Answers the manager's questions (a person at a terminal, or a script)."""

    def answer(self, question: Question) -> str:
        """The operator's answer, in their own words."""
        ...


def is_affirmative(text: str) -> bool:
    """True for a plain yes ("yes", "ok, repeat it", "sure, go ahead")."""
    words = text.lower().strip(" .!").replace(",", " ").split()
    cleaned = " ".join(words)
    return cleaned in _YES or (bool(words) and words[0] in _YES and not any(w in {"no", "not", "don't"} for w in words))


def is_plain_confirmation(text: str) -> bool:
    """A yes that adds nothing: "yes, that is correct", but not "yes, but find the buoys first"."""
    return is_affirmative(text) and "but" not in text.lower().replace(",", " ").split()


class ScriptedOperator:
    """Answers from a fixed list, in order; asking more questions than scripted is an error.

    Args:
        answers: the answers, in the order the questions will come.
    """

    def __init__(self, answers: Iterable[str] = ()) -> None:
        self._answers = deque(answers)
        self.asked: list[Question] = []

    def push(self, answers: Iterable[str]) -> None:
        """Queue more answers (the answers scripted for the next command)."""
        self._answers.extend(answers)

    def answer(self, question: Question) -> str:
        self.asked.append(question)
        if not self._answers:
            msg = f"the script has no answer for the question: {question.text}"
            raise MmfError(msg)
        return self._answers.popleft()

    def clear(self) -> None:
        """Forget answers not asked for."""
        self._answers.clear()

    @property
    def unused(self) -> list[str]:
        """Answers never asked for."""
        return list(self._answers)
