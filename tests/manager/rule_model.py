"""A deterministic planner model for manager tests: plans by rules over the prompt's lines.

It implements the real ``PlannerModel`` protocol, so the manager's prompt building, decoding constraint and
confidence scoring all run for real; only the neural network is replaced by readable rules.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from mmframework.planner.backend import OneOf, OutputConstraint


@dataclass(frozen=True)
class Rule:
    """When the prompt's command matches ``command`` (and its context/extra lines match ``context``), answer."""

    command: str
    plan: str
    context: str = ""
    reflection: str = "1.0"


def _field(prompt: str, label: str) -> str:
    match = re.search(rf"^{re.escape(label)}: (.*)$", prompt, flags=re.MULTILINE)
    return match.group(1) if match else ""


class RuleModel:
    """Answers plans by the first matching rule; self-reflection prompts get the rule's ``reflection``."""

    def __init__(self, rules: Sequence[Rule], default: str = "skip") -> None:
        self.rules = list(rules)
        self.default = default
        self.calls = 0
        self.prompts: list[str] = []

    def _rule(self, prompt: str) -> Rule | None:
        command = _field(prompt, "Command").lower()
        rest = prompt.lower()
        for rule in self.rules:
            if re.search(rule.command, command) and (not rule.context or re.search(rule.context, rest)):
                return rule
        return None

    def generate(
        self,
        prompts: Sequence[str],
        *,
        constraint: OutputConstraint | None,
        temperature: float = 0.0,
        seed: int | None = None,
    ) -> list[str]:
        self.calls += 1
        self.prompts.extend(prompts)
        out = []
        for prompt in prompts:
            rule = self._rule(prompt)
            if isinstance(constraint, OneOf) or "Answer only with:" in prompt:
                out.append(rule.reflection if rule else "0.0")
            else:
                out.append(rule.plan if rule else self.default)
        return out

    def save(self, directory: Path) -> None:
        directory.mkdir(parents=True, exist_ok=True)
        (directory / "rules.txt").write_text("\n".join(r.command for r in self.rules), encoding="utf-8")
