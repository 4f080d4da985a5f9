"""build_tree: spec nodes become the right py_trees classes, names agree, errors name the node's path."""

from __future__ import annotations

from typing import Any

import py_trees
import pytest
from py_trees.common import OneShotPolicy, ParallelPolicy

from mmframework.bt.builder import behaviour_registry, build_tree, default_leaf_name
from mmframework.bt.context import LeafContext
from mmframework.bt.decorators import MissionTimeout
from mmframework.bt.errors import TreeBuildError
from mmframework.plugins import make_host

from .conftest import leaf, toy_spec


def _build(trees: dict[str, Any], registry: Any, name: str | None = None) -> py_trees.behaviour.Behaviour:
    spec = toy_spec(trees)
    return build_tree(spec, name or next(iter(trees)), registry, LeafContext())


def test_composites_keep_memory_and_policy(registry: Any) -> None:
    root = _build(
        {
            "root": {
                "type": "parallel",
                "policy": "success_on_one",
                "children": [
                    {"type": "sequence", "memory": False, "children": [leaf("core.succeed")]},
                    {"type": "selector", "children": [leaf("core.fail")]},
                    {"type": "parallel", "children": [leaf("core.succeed")]},
                ],
            }
        },
        registry,
    )
    assert isinstance(root, py_trees.composites.Parallel)
    assert isinstance(root.policy, ParallelPolicy.SuccessOnOne)
    seq, sel, par = root.children
    assert isinstance(seq, py_trees.composites.Sequence) and seq.memory is False
    assert isinstance(sel, py_trees.composites.Selector) and sel.memory is True
    assert isinstance(par, py_trees.composites.Parallel) and isinstance(par.policy, ParallelPolicy.SuccessOnAll)


@pytest.mark.parametrize(
    ("kind", "cls"),
    [
        ("retry", py_trees.decorators.Retry),
        ("repeat", py_trees.decorators.Repeat),
        ("timeout", MissionTimeout),
        ("inverter", py_trees.decorators.Inverter),
        ("success_is_failure", py_trees.decorators.SuccessIsFailure),
        ("failure_is_success", py_trees.decorators.FailureIsSuccess),
        ("running_is_failure", py_trees.decorators.RunningIsFailure),
        ("one_shot", py_trees.decorators.OneShot),
    ],
)
def test_decorators(kind: str, cls: Any, registry: Any) -> None:
    root: Any = _build(
        {"root": {"type": kind, "attempts": 4, "duration": 7.5, "child": leaf("core.succeed")}}, registry
    )
    assert type(root) is cls
    if kind == "retry":
        assert root.num_failures == 4
    if kind == "repeat":
        assert root.num_success == 4
    if kind == "timeout":
        assert root.duration == 7.5
    if kind == "one_shot":
        assert root.policy == OneShotPolicy.ON_SUCCESSFUL_COMPLETION


def test_names_roots_after_subtrees_and_leaves_after_behaviours(registry: Any) -> None:
    root = _build(
        {
            "outer": {
                "type": "sequence",
                "children": [
                    leaf("core.succeed"),
                    leaf("core.succeed", name="named leaf"),
                    {"type": "subtree", "subtree": "inner"},
                    {"type": "subtree", "subtree": "inner", "name": "renamed inner"},
                ],
            },
            "inner": {"type": "selector", "children": [leaf("test.flaky")]},
        },
        registry,
    )
    assert root.name == "outer"
    assert [c.name for c in root.children] == ["succeed", "named leaf", "inner", "renamed inner"]
    # Inlined: the reference is replaced by a fresh copy of the subtree, not shared.
    assert root.children[2] is not root.children[3]
    assert isinstance(root.children[2], py_trees.composites.Selector)
    assert default_leaf_name("rami.check_gate_known") == "check gate known"


def test_leaves_get_the_context_and_params(registry: Any) -> None:
    spec = toy_spec({"root": leaf("core.log", message="hello", level="warn")})
    context = LeafContext()
    root: Any = build_tree(spec, "root", registry, context)
    assert root.context is context
    assert root.message == "hello" and root.level == "WARN"


def test_unknown_behaviour_names_path_subtrees_and_known_names(registry: Any) -> None:
    trees = {
        "outer": {"type": "sequence", "children": [leaf("core.succeed"), {"type": "subtree", "subtree": "inner"}]},
        "inner": {"type": "retry", "child": leaf("test.nope")},
    }
    with pytest.raises(
        TreeBuildError,
        match=r"behavior_trees\.inner\.child \(in outer > inner\): "
        r"unknown behaviour 'test\.nope' \(known: .*core\.succeed.*\)",
    ):
        _build(trees, registry)


def test_bad_params_name_the_node(registry: Any) -> None:
    with pytest.raises(
        TreeBuildError,
        match=r"behavior_trees\.root\.children\.0: behaviour 'core\.wait' rejects "
        r"its params \(colour\)",
    ):
        _build({"root": {"type": "sequence", "children": [leaf("core.wait", colour="red")]}}, registry)
    with pytest.raises(TreeBuildError, match=r"behavior_trees\.root: behaviour 'core\.wait': ticks must be"):
        _build({"root": leaf("core.wait", ticks=0)}, registry)
    with pytest.raises(TreeBuildError, match=r"unknown memory field 'nope' \(known: count, flag, colours\)"):
        spec = toy_spec({"root": leaf("core.check_memory", field="nope")})
        build_tree(spec, "root", registry, LeafContext(memory_defaults={"count": 0, "flag": False, "colours": []}))


def test_factory_must_return_a_behaviour() -> None:
    with pytest.raises(TreeBuildError, match=r"made a str, not a py_trees Behaviour"):
        _build({"root": leaf("test.text")}, {"test.text": lambda name, context: "text"})


def test_unknown_subtree(registry: Any) -> None:
    with pytest.raises(TreeBuildError, match=r"unknown subtree 'nope' \(known: root\)"):
        _build({"root": leaf("core.succeed")}, registry, "nope")


def test_registry_sources() -> None:
    host = make_host()
    assert behaviour_registry(host) is behaviour_registry(host.behaviours())
    assert "core.succeed" in behaviour_registry(host)
    plain = {"x": object}
    assert behaviour_registry(plain) is plain
    with pytest.raises(TypeError, match="expected a plugin host"):
        behaviour_registry(42)
