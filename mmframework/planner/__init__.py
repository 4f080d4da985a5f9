"""Planner: natural-language command -> behaviour-tree task tags.

Importing this package is cheap (no torch); backends load lazily via
``get_backend``.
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
from mmframework.planner.registry import BACKEND_NAMES, DEFAULT_BACKEND, get_backend

__all__ = [
    "BACKEND_NAMES",
    "DEFAULT_ANSWER_OPTIONS",
    "DEFAULT_BACKEND",
    "TAG_SEPARATOR",
    "EpochMetrics",
    "ModelBackend",
    "ModelNotFoundError",
    "OneOf",
    "OutputConstraint",
    "PlannerModel",
    "ProgressCallback",
    "TagSequence",
    "TrainExample",
    "TrainResult",
    "TrainSettings",
    "get_backend",
]
