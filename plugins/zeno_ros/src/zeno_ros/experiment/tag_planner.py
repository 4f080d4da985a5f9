"""A planner that takes the operator's command as the plan: the rule-based operator behind the real manager.

The manager, its queue numbering, the world and the failure context are the real ones; only the language
model is replaced by "the command is the tag list". Used to record the failure contexts the Zeno trees
really produce (``failures.py``) and by tests.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from mmframework.planner.plan import Plan
from mmframework.planning import PlanOutcome, PlanRequest

if TYPE_CHECKING:
    from mmframework.memory import MissionMemory
    from mmframework.plugins import PluginHost
    from mmframework.spec.models import VehicleSpec


class TagPlanner:
    """Plans ``"a, b"`` as the tags ``a``, ``b``; failure and repeat prompts plan ``skip`` (nothing more).

    Args:
        spec: the vehicle spec.
        host: the plugin host (for the missions file's tags).
    """

    def __init__(self, spec: VehicleSpec, host: PluginHost) -> None:
        self.spec = spec
        self.host = host

    def known_tags(self) -> Sequence[str]:
        from mmframework.prompts import output_tags

        return output_tags(self.host.vehicle_for(self.spec))

    def plan(self, memory: MissionMemory, request: PlanRequest, *, score: bool) -> PlanOutcome:
        text = self.spec.manager.skip_tag if request.kind in {"failure", "repeat"} else request.command
        plan = Plan.parse(text)
        return PlanOutcome(request.command, plan, plan.unknown(self.known_tags()), cs=100.0)
