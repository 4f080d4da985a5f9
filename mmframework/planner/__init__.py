"""Planner: natural-language command -> behaviour-tree task tags.

Importing this package is cheap (no torch); the built-in plugin registers the backends and imports
their modules only when one is built (``PluginHost.model_backends``).
"""

from __future__ import annotations

from mmframework.planner.backend import (
    DEFAULT_ANSWER_OPTIONS,
    TAG_SEPARATOR,
    EpochMetrics,
    ModelBackend,
    OneOf,
    OutputConstraint,
    PlannerModel,
    ProgressCallback,
    TagSequence,
    TrainExample,
    TrainResult,
    TrainSettings,
)
from mmframework.planner.errors import ModelNotFoundError
from mmframework.planner.plan import Plan

__all__ = [
    "DEFAULT_ANSWER_OPTIONS",
    "TAG_SEPARATOR",
    "EpochMetrics",
    "ModelBackend",
    "ModelNotFoundError",
    "OneOf",
    "OutputConstraint",
    "Plan",
    "PlannerModel",
    "ProgressCallback",
    "TagSequence",
    "TrainExample",
    "TrainResult",
    "TrainSettings",
]
