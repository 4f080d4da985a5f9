"""Confidence of planner outputs (thesis 4.4): Observed Consistency, Self-reflection Certainty, CS.

The scorer (``scorer``) needs a planner; the formulas (``scores``), the paraphrasers
(``paraphrase``) and the calibration metrics (``calibration``) are pure and torch-free.
"""

from __future__ import annotations

from mmframework.confidence.paraphrase import LexicalParaphraser, ModelParaphraser, Paraphraser, make_paraphraser
from mmframework.confidence.scorer import (
    Confidence,
    ConfidenceRequest,
    score_confidence,
    score_confidence_batch,
)
from mmframework.confidence.scores import (
    confidence_score,
    observed_consistency,
    parse_reflection,
    self_reflection_certainty,
)

__all__ = [
    "Confidence",
    "ConfidenceRequest",
    "LexicalParaphraser",
    "ModelParaphraser",
    "Paraphraser",
    "confidence_score",
    "make_paraphraser",
    "observed_consistency",
    "parse_reflection",
    "score_confidence",
    "score_confidence_batch",
    "self_reflection_certainty",
]
