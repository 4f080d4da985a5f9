"""Planning: the request, the outcome, and the one path from a command to a plan (``ModelPlanner``).

Below both pipelines: the manager plans through it online, the evaluation offline.
"""

from __future__ import annotations

from mmframework.planning.model_planner import ModelPlanner
from mmframework.planning.outcome import Planner, PlanOutcome, PlanRequest, PromptedRequest

__all__ = ["ModelPlanner", "PlanOutcome", "PlanRequest", "Planner", "PromptedRequest"]
