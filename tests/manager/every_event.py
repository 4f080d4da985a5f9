"""A real RAMI session that makes the manager record every kind of event (``EVENT_KINDS``).

The real manager, prompts, confidence, decision, trees and world run; the rule model (``rule_model``) stands in
for the network so that each path is reached on purpose: a task that fails until the manager gives up, a
confirmed plan kept against its re-plan, a dialogue that ends in "rephrase", a repeated mission, a skip, an
operation that always asks (answered yes, then no), a stop, a command that ends in an error, a task whose
outcome over a link is unknown, and a resumed session. A lost and a regained link
come from the live console's own link watch (``mmframework.web.live``), fed a silence it measured.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from rule_model import Rule, RuleModel

from mmframework.bt.executor import TaskResult
from mmframework.manager import ScriptedOperator
from mmframework.manager.session import open_manager
from mmframework.manager.session_log import read_session_log
from mmframework.manager.state import ManagerState, PendingTask
from mmframework.planning import ModelPlanner
from mmframework.plugins import PluginHost
from mmframework.web.live import LinkLiveness

RULES = [
    Rule("gate", "pass through"),  # fails without the buoys, re-planned the same until the manager gives up
    Rule("buoys", "find yellow buoy, pass through", context="clarification: yes"),  # a re-plan that contradicts
    # Unsure (its paraphrases plan nothing, it doubts itself): asks.
    Rule("buoys", "find yellow buoy", reflection="0.3", context="(?m)^command: look for the buoys$"),
    # Always unsure: the dialogue ends in "rephrase".
    Rule("wobble", "survey", reflection="0.0", context="(?m)^command: wobble about$"),
    Rule("surface", "surface"),
    Rule("photo", "skip"),
    Rule("forget", "clear memory"),
    Rule("look around", "survey, skip"),
]

# (command, the operator's answers to its questions)
COMMANDS: list[tuple[str, list[str]]] = [
    ("cross the gate", []),
    ("look for the buoys", ["yes, that is correct"]),
    ("wobble about", ["hmm", "maybe", "not sure", "I will rephrase it"]),
    ("surface", []),
    ("surface again", ["yes, repeat it"]),
    ("take a photo", []),
    ("look around", []),
    ("forget everything", ["yes"]),
    ("forget it all", ["yes, repeat it", "no"]),  # asked again: it ran before; then not confirmed
    ("stop", []),
]


def every_event(host: PluginHost, folder: Path) -> list[dict[str, Any]]:
    """Run the session in ``folder`` and return its session log: every kind of ``EVENT_KINDS`` at least once."""
    spec = host.load_vehicle("rami_poc")
    manager = open_manager(
        host, "rami_poc", session_dir=folder, planner=ModelPlanner(host.vehicle_for(spec), RuleModel(RULES))
    )
    try:
        for command, answers in COMMANDS:
            manager.operator = ScriptedOperator(answers)
            manager.handle(command)
        # A command that ends in an error (a plugin's bug): one line for the operator, the session goes on.
        manager.record_failure("check the valve", ValueError("the valve sensor did not answer"))
        # A task over a link whose outcome is unknown: the manager asks before it re-plans (answered no).
        manager.operator = ScriptedOperator(["no"])
        unknown = TaskResult("survey", "UNKNOWN", (), 0, 0.0, 0.0, reason="no answer to the cancel in 2.0 s")
        manager._replan_unknown(PendingTask("survey", "look around"), unknown)
        liveness = LinkLiveness("/odom", link_lost_s=3.0, emit=manager.emit, started=100.0)
        liveness.heard(100.5)
        liveness.check(103.537)  # 3.037 s of silence: lost
        liveness.heard(110.2)  # back after 9.7 s
    finally:
        manager.close()
    ManagerState(manager.memory.as_dict(), list(manager.completed), [PendingTask("survey", "look around")]).save(
        folder / "state.json"
    )
    resumed = open_manager(
        host,
        "rami_poc",
        session_dir=folder,
        resume=True,
        planner=ModelPlanner(host.vehicle_for(spec), RuleModel(RULES)),
    )
    try:
        resumed.run_pending()
    finally:
        resumed.close()
    return read_session_log(folder / "session.jsonl")
