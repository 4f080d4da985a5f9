"""Prompts of the planner: classic, clarification, failure, repeat, self-reflection and paraphrase.

``build_prompt`` is what the manager calls; the per-type functions take typed inputs and are pure.
"""

from __future__ import annotations

from .build import available_operations, build_prompt, output_tags, prompt_context, render_prompt
from .inputs import PLAN_SEPARATOR, PROMPT_KINDS, Clarification, FailureContext, PromptKind, RepeatAnswer, plan_text
from .render import (
    clarification_prompt,
    classic_prompt,
    failure_prompt,
    paraphrase_prompt,
    repeat_prompt,
    self_reflection_prompt,
)

__all__ = [
    "PLAN_SEPARATOR",
    "PROMPT_KINDS",
    "Clarification",
    "FailureContext",
    "PromptKind",
    "RepeatAnswer",
    "available_operations",
    "build_prompt",
    "clarification_prompt",
    "classic_prompt",
    "failure_prompt",
    "output_tags",
    "paraphrase_prompt",
    "plan_text",
    "prompt_context",
    "render_prompt",
    "repeat_prompt",
    "self_reflection_prompt",
]
