"""The mission manager (thesis figure 3): command → plan → confidence → dialogue → behavior trees."""

from __future__ import annotations

from mmframework.planning import ModelPlanner, PlanOutcome, PlanRequest

from .manager import CommandOutcome, MissionManager
from .operator import Operator, Question, ScriptedOperator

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
