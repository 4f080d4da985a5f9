"""The BSDetector-style scores of thesis 4.4 as pure functions: OC, SRC and their combination CS.

All scores are percentages in ``[0, 100]``.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from mmframework.planner.plan import Plan

REFLECTION_VALUES: dict[str, float] = {"1.0": 1.0, "0.5": 0.5, "0.0": 0.0}
"""The three answers a self-reflection prompt allows, and the certainty each stands for."""

UNPARSEABLE_CERTAINTY = 0.5
"""Certainty of an answer that is none of the three: the model is treated as "not sure"."""

_NUMBER = re.compile(r"^\s*([01](?:\.[05]0*)?|\.5)\s*$")


def observed_consistency(original: Plan, variant_plans: Sequence[Plan]) -> float:
    """Share of variant plans equal to the original plan (the same tags in order), in percent (thesis eq. 12-13).

    Args:
        original: The plan generated for the operator's command.
        variant_plans: One plan per command variant.

    Returns:
        ``100 * matches / len(variant_plans)``; 0.0 when there are no variants.
    """
    if not variant_plans:
        return 0.0
    return 100.0 * sum(plan == original for plan in variant_plans) / len(variant_plans)


def parse_reflection(answer: str) -> float:
    """The certainty of one self-reflection answer: 1.0, 0.5 or 0.0; anything else counts as 0.5.

    Accepts the three options with surrounding whitespace, a trailing full stop or extra zeros
    (``"1"``, ``"1.00"``, ``"0.5."``); words or other numbers are unparseable.
    """
    text = answer.strip().rstrip(".").strip()
    match = _NUMBER.match(text)
    if match is None:
        return UNPARSEABLE_CERTAINTY
    value = float(match.group(1))
    return value if value in (0.0, 0.5, 1.0) else UNPARSEABLE_CERTAINTY


def self_reflection_certainty(answers: Sequence[str]) -> float:
    """Mean certainty of the self-reflection answers, in percent.

    Thesis eq. 16 sums the answers without dividing by their number; the mean is what keeps SRC
    on the same 0-100 scale as OC, which eq. 17 needs, so the mean is used here.

    Args:
        answers: The model's raw answers, one per SRC variant.

    Returns:
        ``100 * mean(parse_reflection(a))``; 0.0 when there are no answers.
    """
    if not answers:
        return 0.0
    return 100.0 * sum(parse_reflection(a) for a in answers) / len(answers)


def confidence_score(oc: float, src: float, beta: float) -> float:
    """CS = beta * OC + (1 - beta) * SRC (thesis eq. 17), in percent.

    Raises:
        ValueError: If ``beta`` is outside ``[0, 1]``.
    """
    if not 0.0 <= beta <= 1.0:
        msg = f"beta must be in [0, 1], got {beta}"
        raise ValueError(msg)
    return beta * oc + (1.0 - beta) * src


__all__ = [
    "REFLECTION_VALUES",
    "UNPARSEABLE_CERTAINTY",
    "confidence_score",
    "observed_consistency",
    "parse_reflection",
    "self_reflection_certainty",
]
