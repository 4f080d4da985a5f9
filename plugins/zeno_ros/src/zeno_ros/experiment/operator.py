"""A scripted operator who knows what each task means: confirms the right mission, corrects a wrong one.

It stands in for the person at the chat (thesis 6.6.2, 7.3.2): the clarification question shows the proposed
plan, and the operator compares it with the plan they mean for the task; asked whether to repeat a completed
mission, they say yes only when that mission is what they asked for.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from mmframework.manager.operator import Question

from .sessions import Operator, Step


@dataclass
class Answer:
    """One question and the operator's answer."""

    kind: str
    question: str
    answer: str


@dataclass
class TaskOperator:
    """Answers the manager's questions for the current step of a session.

    Attributes:
        operator: the scripted operator's phrasings.
        step: the step being served (set before each command).
        answers: every question asked and answered, in order.
    """

    operator: Operator
    step: Step | None = None
    answers: list[Answer] = field(default_factory=list)

    def answer(self, question: Question) -> str:
        """Confirm the meant plan, correct another one, decline a repeat not asked for."""
        step = self.step
        if step is None:
            text = self.operator.decline_repeat
        elif question.kind == "repeat":
            text = "yes" if tuple(question.plan) == step.task.expect else self.operator.decline_repeat
        elif question.kind == "clarify":
            if tuple(question.plan) == step.task.expect:
                text = self.operator.confirm
            else:
                text = self.operator.corrections.get(step.task.id, step.command)
        else:  # rephrase: the dialogue gave up; the operator says so and the command ends
            text = "ok"
        self.answers.append(Answer(question.kind, question.text, text))
        return text
