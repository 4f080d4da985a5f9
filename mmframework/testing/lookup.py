"""A deterministic planner for tests: answers come from lookup tables, every ``generate`` call is recorded.

``LookupBackend`` implements ``ModelBackend`` without torch: ``train`` memorises the training
targets by prompt, by command plus context and by command, so the training and evaluation code
paths (adapter cache, metadata, reports) can be tested in milliseconds. Register it from a test
plugin through the ``mmf_register_model_backends`` hook.
"""

from __future__ import annotations

import json
import os
import shutil
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from mmframework.planner.backend import (
    EpochMetrics,
    OneOf,
    OutputConstraint,
    ProgressCallback,
    TagSequence,
    TrainExample,
    TrainResult,
    TrainSettings,
)
from mmframework.planner.plan import Plan

REFLECTION_MARKER = "You previously generated"
PARAPHRASE_MARKER = "Paraphrase the following command"
LOOKUP_FILE = "lookup.json"


def prompt_field(prompt: str, label: str) -> str:
    """The text after ``label:`` on the prompt line that starts with it (normalised), or ``""``."""
    prefix = label.lower() + ":"
    for line in prompt.splitlines():
        if line.strip().lower().startswith(prefix):
            return " ".join(line.strip()[len(prefix) :].split()).lower()
    return ""


def paraphrased_command(prompt: str) -> str:
    """The command of a paraphrase prompt (the text after the last colon)."""
    return " ".join(prompt.rsplit(":", 1)[-1].split()).lower()


@dataclass(frozen=True)
class GenerateCall:
    """One recorded ``generate`` call."""

    prompts: tuple[str, ...]
    constraint: OutputConstraint | None
    temperature: float
    seed: int | None


@dataclass
class LookupPlanner:
    """A ``PlannerModel`` whose answers are known in advance.

    Attributes:
        plans: Full prompt, ``command | context`` or command (lower case) to plan, tried in that order.
        reflections: Command to self-reflection answer; ``default_reflection`` otherwise.
        paraphrases: Command to the text a paraphrase prompt returns; the command itself otherwise.
        default_plan: Plan for a prompt no table knows.
        losses: Prompt to loss returned by ``score``; 0.0 for known targets, 1.0 otherwise.
        calls: Every ``generate`` call, in order.
    """

    plans: dict[str, str] = field(default_factory=dict)
    reflections: dict[str, str] = field(default_factory=dict)
    paraphrases: dict[str, str] = field(default_factory=dict)
    default_plan: str = "skip"
    default_reflection: str = "1.0"
    calls: list[GenerateCall] = field(default_factory=list)

    def generate(
        self,
        prompts: Sequence[str],
        *,
        constraint: OutputConstraint | None,
        temperature: float = 0.0,
        seed: int | None = None,
    ) -> list[str]:
        """Answer every prompt from the tables; records the call."""
        self.calls.append(GenerateCall(tuple(prompts), constraint, temperature, seed))
        return [self._answer(p, constraint) for p in prompts]

    def _answer(self, prompt: str, constraint: OutputConstraint | None) -> str:
        if PARAPHRASE_MARKER in prompt:
            command = paraphrased_command(prompt)
            return self.paraphrases.get(command, command)
        command = prompt_field(prompt, "command")
        if REFLECTION_MARKER in prompt:
            answer = self.reflections.get(command, self.default_reflection)
            if isinstance(constraint, OneOf) and answer not in constraint.options:
                return constraint.options[-1]
            return answer
        context = prompt_field(prompt, "current knowledge")
        plan = self.plans.get(prompt) or self.plans.get(f"{command} | {context}") or self.plans.get(command)
        plan = plan or self.default_plan
        if isinstance(constraint, TagSequence):
            kept = [t for t in Plan.parse(plan).tags if t in constraint.tags]
            plan = Plan(tuple(kept)).text or constraint.tags[-1]
        return plan

    def score(self, prompts: Sequence[str], targets: Sequence[str]) -> list[float]:
        """Loss per example: 0.0 when the greedy answer is the target, else 1.0."""
        outs = [self._answer(p, None) for p in prompts]
        return [0.0 if o == t else 1.0 for o, t in zip(outs, targets, strict=True)]

    def save(self, directory: Path) -> None:
        """Write the tables as ``lookup.json``."""
        directory.mkdir(parents=True, exist_ok=True)
        data = {
            "plans": self.plans,
            "reflections": self.reflections,
            "paraphrases": self.paraphrases,
            "default_plan": self.default_plan,
            "default_reflection": self.default_reflection,
        }
        (directory / LOOKUP_FILE).write_text(json.dumps(data, indent=2, sort_keys=True), encoding="utf-8")

    @classmethod
    def read(cls, directory: Path) -> LookupPlanner:
        """Load tables written by ``save``."""
        data: Mapping[str, Any] = json.loads((directory / LOOKUP_FILE).read_text(encoding="utf-8"))
        return cls(
            plans=dict(data["plans"]),
            reflections=dict(data["reflections"]),
            paraphrases=dict(data["paraphrases"]),
            default_plan=data["default_plan"],
            default_reflection=data["default_reflection"],
        )


class LookupBackend:
    """A torch-free ``ModelBackend`` that memorises its training set (for tests)."""

    name = "lookup"

    def __init__(self) -> None:
        self.train_calls = 0

    def train(
        self,
        train: Sequence[TrainExample],
        val: Sequence[TrainExample],
        settings: TrainSettings,
        out_dir: Path,
        progress: ProgressCallback | None = None,
        resume: bool = False,
    ) -> TrainResult:
        """Memorise ``train``; ``settings.epochs`` epochs (``keep_epoch`` if sooner), each with the same metrics."""
        started = time.perf_counter()
        self.train_calls += 1
        planner = LookupPlanner()
        for ex in train:
            if REFLECTION_MARKER in ex.prompt:
                continue
            command = prompt_field(ex.prompt, "command")
            context = prompt_field(ex.prompt, "current knowledge")
            planner.plans[ex.prompt] = ex.target
            planner.plans.setdefault(f"{command} | {context}", ex.target)
            planner.plans.setdefault(command, ex.target)
        right = sum(planner._answer(ex.prompt, None) == ex.target for ex in val)
        accuracy = right / len(val) if val else 1.0
        history = []
        epochs = settings.last_epoch
        for epoch in range(1, epochs + 1):
            if progress is not None:
                progress(epoch, epochs, 1.0 / epoch, 0.0)
            history.append(EpochMetrics(epoch, 1.0 / epoch, 1.0 - accuracy, accuracy, accuracy, 0.0, epoch))
        tmp = out_dir.with_name(out_dir.name + ".partial")
        planner.save(tmp)
        if out_dir.exists():
            shutil.rmtree(out_dir)
        os.replace(tmp, out_dir)
        return TrainResult(
            out_dir,
            tuple(history),
            epochs,
            len(planner.plans),
            10 * len(planner.plans) + 1,
            time.perf_counter() - started,
            0.0,
        )

    def load(self, directory: Path) -> LookupPlanner:
        """Read a memorised planner."""
        return LookupPlanner.read(directory)


__all__ = ["GenerateCall", "LookupBackend", "LookupPlanner", "paraphrased_command", "prompt_field"]
