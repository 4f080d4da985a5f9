"""The mission manager (thesis figure 3): command → plan → confidence → dialogue → behavior trees."""

from __future__ import annotations

from .manager import CommandOutcome, MissionManager
from .operator import Operator, Question, ScriptedOperator
from .planning import ModelPlanner, PlanOutcome, PlanRequest

__all__ = [
    "CommandOutcome",
    "MissionManager",
    "ModelPlanner",
    "Operator",
    "PlanOutcome",
    "PlanRequest",
    "Question",
    "ScriptedOperator",
]
