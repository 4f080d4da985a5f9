"""Behavior-tree execution: build py_trees trees from the spec, run one operation at a time, record events.

The manager calls::

    vehicle = host.vehicle(name)
    executor = Executor(vehicle, world=vehicle.make_world(None, seed), memory=memory)
    result = executor.run_task("pass through", {}, should_stop=lambda: stop_requested)
    if result.status == "FAILURE":
        sentences = events_as_sentences(result)
"""

from __future__ import annotations

from mmframework.world import MissionClock

from .blackboard import MemoryBlackboard, memory_client, memory_key
from .builder import BehaviourFactory, BehaviourRegistry, behaviour_registry, build_tree, node_name
from .clock import SimulatedClock, WallClock
from .context import MEMORY_NAMESPACE, LeafContext
from .decorators import MissionTimeout
from .errors import TaskError, TreeBuildError
from .executor import DEFAULT_MAX_TICKS, Executor, TaskResult, TaskStatus
from .leaves import Step
from .render import render_ascii, render_dot
from .task_events import events_as_sentences, is_status_change, log_lines, status_change

__all__ = [
    "DEFAULT_MAX_TICKS",
    "MEMORY_NAMESPACE",
    "BehaviourFactory",
    "BehaviourRegistry",
    "Executor",
    "LeafContext",
    "MemoryBlackboard",
    "MissionClock",
    "MissionTimeout",
    "SimulatedClock",
    "Step",
    "TaskError",
    "TaskResult",
    "TaskStatus",
    "TreeBuildError",
    "WallClock",
    "behaviour_registry",
    "build_tree",
    "events_as_sentences",
    "is_status_change",
    "log_lines",
    "memory_client",
    "memory_key",
    "node_name",
    "render_ascii",
    "render_dot",
    "status_change",
]
