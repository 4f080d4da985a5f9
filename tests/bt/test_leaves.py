"""core.* leaves and the Step base class."""

from __future__ import annotations

from typing import Any

import pytest

from mmframework.bt.context import LeafContext
from mmframework.bt.executor import Executor
from mmframework.bt.leaves import CORE_BEHAVIOURS, CheckMemory, Log, Step, Wait
from mmframework.memory import MissionMemory
from mmframework.plugins import make_host

from .conftest import leaf, toy_spec


def test_builtins_register_every_core_leaf() -> None:
    registry = make_host().behaviours()
    assert {n for n, owner in registry.owners.items() if owner == "builtins"} == set(CORE_BEHAVIOURS)


@pytest.mark.parametrize(
    ("params", "memory", "expected"),
    [
        ({"field": "flag"}, {"flag": True}, "SUCCESS"),
        ({"field": "flag"}, {}, "FAILURE"),
        ({"field": "count", "equals": 2}, {"count": 2}, "SUCCESS"),
        ({"field": "count", "not_equals": 2}, {"count": 2}, "FAILURE"),
        ({"field": "count", "at_most": 1}, {"count": 2}, "FAILURE"),
        ({"field": "colours", "contains": "red"}, {"colours": ["red"]}, "SUCCESS"),
    ],
)
def test_check_memory(params: dict[str, Any], memory: dict[str, Any], expected: str, registry: Any) -> None:
    spec = toy_spec({"check": leaf("core.check_memory", **params)})
    assert Executor(spec, behaviours=registry, memory=MissionMemory(spec, memory)).run_task("check").status == expected


def test_check_memory_takes_one_comparison() -> None:
    with pytest.raises(ValueError, match="expected at most one of equals, not_equals"):
        CheckMemory("c", LeafContext(), field="count", equals=1, at_least=0)
    with pytest.raises(ValueError, match="got bigger"):
        CheckMemory("c", LeafContext(), field="count", bigger=1)


def test_log_and_wait_checks() -> None:
    with pytest.raises(ValueError, match="Unknown log level 'loud'"):
        Log("l", LeafContext(), message="x", level="loud")
    with pytest.raises(ValueError, match="seconds must not be negative"):
        Wait("w", LeafContext(), seconds=-1)
    with pytest.raises(ValueError, match="ticks must be a positive integer, got True"):
        Step("s", LeafContext(), ticks=True)


def test_wait_for_mission_seconds(registry: Any) -> None:
    spec = toy_spec({"pause": leaf("core.wait", ticks=1, seconds=4.5)})
    result = Executor(spec, behaviours=registry, tick_period=1.0).run_task("pause")
    assert result.status == "SUCCESS" and result.ticks == 6  # done at mission time 5.0 >= 4.5


def test_core_fail_without_message_is_silent(run: Any) -> None:
    result = run({"nope": leaf("core.fail", ticks=2)})
    assert result.status == "FAILURE" and result.ticks == 2 and result.reason == ""
