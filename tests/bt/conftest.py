"""A toy vehicle for the executor tests: three memory fields, one operation per subtree, test leaves.

The test leaves are small real py_trees behaviours of the kind a plugin provides (a leaf that fails a
given number of times, one that counts in memory, one that writes a value its field refuses); everything
else, core.* leaves included, is the framework's own code.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import py_trees
import pytest
from py_trees.common import Status

from mmframework.bt.blackboard import memory_client
from mmframework.bt.context import LeafContext
from mmframework.bt.executor import Executor
from mmframework.plugins import make_host
from mmframework.spec.models import VehicleSpec

MEMORY = [
    {"name": "count", "type": "int", "default": 0, "minimum": 0, "maximum": 5, "render": "Count {{ value }}"},
    {"name": "flag", "type": "bool", "default": False, "render": "{{ 'Flag up' if value else '' }}"},
    {"name": "colours", "type": "list", "default": [], "render": "Colours: {{ value | join(', ') }}"},
]


def toy_spec(trees: dict[str, Any], operations: list[dict[str, Any]] | None = None) -> VehicleSpec:
    """A valid spec with ``trees``; one operation per tree (tag = name with spaces) unless given."""
    ops = (
        operations
        if operations is not None
        else [{"tag": name.replace("_", " "), "description": f"runs {name}", "subtree": name} for name in trees]
    )
    ops = [*ops, {"tag": "skip", "description": "does nothing", "subtree": None}]
    return VehicleSpec.model_validate(
        {
            "vehicle": {"name": "toy", "description": "A toy vehicle for executor tests."},
            "operations": ops,
            "memory": MEMORY,
            "behavior_trees": trees,
            "dataset": {
                "requests": {"r": {"train": ["do it"], "test": ["do it now"]}},
                "plans": [{"id": "p", "request": "r", "plan": [ops[0]["tag"]]}],
            },
        }
    )


def leaf(behaviour: str, **params: Any) -> dict[str, Any]:
    """A behaviour node."""
    node: dict[str, Any] = {"type": "behaviour", "behaviour": behaviour}
    if "name" in params:
        node["name"] = params.pop("name")
    if params:
        node["params"] = params
    return node


class Flaky(py_trees.behaviour.Behaviour):
    """``test.flaky``: FAILURE on its first ``failures`` runs, SUCCESS after; one RUNNING tick each run."""

    def __init__(self, name: str, context: LeafContext, *, failures: int = 1) -> None:
        super().__init__(name=name)
        self.context = context
        self.failures = failures
        self.runs = 0
        self.first = True

    def initialise(self) -> None:
        self.runs += 1
        self.first = True

    def update(self) -> Status:
        if self.first:
            self.first = False
            return Status.RUNNING
        if self.runs <= self.failures:
            self.context.emit("WARN", f"attempt {self.runs} failed")
            return Status.FAILURE
        self.context.emit("INFO", f"attempt {self.runs} worked")
        return Status.SUCCESS


class Increment(py_trees.behaviour.Behaviour):
    """``test.increment``: add one to memory ``count`` and append ``colour`` to ``colours``, in place."""

    def __init__(self, name: str, context: LeafContext, *, colour: str = "red") -> None:
        super().__init__(name=name)
        self.colour = colour
        self.memory = memory_client(self, read=["flag"], write=["count", "colours"])

    def update(self) -> Status:
        self.memory.count = self.memory.count + 1
        # In-place mutation of a list on the board must still reach the memory.
        self.memory.colours.append(self.colour)
        return Status.SUCCESS


class BadWriter(py_trees.behaviour.Behaviour):
    """``test.bad_writer``: write a count above the field's maximum."""

    def __init__(self, name: str, context: LeafContext) -> None:
        super().__init__(name=name)
        self.memory = memory_client(self, write=["count"])

    def update(self) -> Status:
        self.memory.count = 99
        return Status.RUNNING


TEST_BEHAVIOURS: dict[str, Callable[..., py_trees.behaviour.Behaviour]] = {
    "test.flaky": Flaky,
    "test.increment": Increment,
    "test.bad_writer": BadWriter,
}


@pytest.fixture
def registry() -> dict[str, Callable[..., py_trees.behaviour.Behaviour]]:
    """The host's behaviours (core.* from the built-ins, the bundled plugins') plus the test leaves."""
    return {**make_host().behaviours().items, **TEST_BEHAVIOURS}


@pytest.fixture
def run(registry: dict[str, Callable[..., py_trees.behaviour.Behaviour]]) -> Callable[..., Any]:
    """``run(trees, tag=None, **run_task_kwargs)``: a fresh executor over ``toy_spec(trees)`` running one task."""

    def _run(trees: dict[str, Any], tag: str | None = None, **kwargs: Any) -> Any:
        spec = toy_spec(trees)
        executor = Executor(spec, behaviours=registry)
        return executor.run_task(tag or next(iter(trees)).replace("_", " "), **kwargs)

    return _run
