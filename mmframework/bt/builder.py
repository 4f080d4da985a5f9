"""Build py_trees trees from the spec's ``behavior_trees`` section.

Subtree references are inlined, so the built tree is one plain py_trees tree. Node names come from
``node_name`` so that the renderer, the builder and the recorded events all agree.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

import py_trees
from py_trees.common import OneShotPolicy, ParallelPolicy

from mmframework.spec.models import BehaviourNode, CompositeNode, DecoratorNode, SubtreeRef

from .context import LeafContext
from .decorators import MissionTimeout
from .errors import TreeBuildError

if TYPE_CHECKING:
    from mmframework.spec.models import TreeNode, VehicleSpec

BehaviourFactory = Callable[..., py_trees.behaviour.Behaviour]
"""``factory(name=..., context=LeafContext, **params)`` returning a leaf."""

BehaviourRegistry = Mapping[str, BehaviourFactory]
"""Behaviour name (``rami.survey``) to its factory."""


def behaviour_registry(source: Any) -> BehaviourRegistry:
    """The behaviour factories of a ``PluginHost``, a host ``Registry`` or a plain mapping.

    Args:
        source: a ``PluginHost`` (its ``behaviours()`` registry is used), a ``Registry`` (its ``items``)
            or a mapping of behaviour name to factory.
    """
    behaviours = getattr(source, "behaviours", None)
    if callable(behaviours):
        source = behaviours()
    items = getattr(source, "items", None)
    if isinstance(items, Mapping):
        return items
    if isinstance(source, Mapping):
        return source
    msg = f"expected a plugin host, a behaviour registry or a mapping, got {type(source).__name__}"
    raise TypeError(msg)


def default_leaf_name(behaviour: str) -> str:
    """The name shown for a leaf without ``name``: ``rami.check_gate_known`` -> ``check gate known``."""
    return behaviour.rsplit(".", 1)[-1].replace("_", " ")


def node_name(node: TreeNode, *, root_of: str | None = None) -> str:
    """The name a spec node gets in the built tree, in rendered trees and in events.

    Args:
        node: the spec node.
        root_of: the subtree name when ``node`` is a subtree's root (roots are named after their subtree).
    """
    if node.name:
        return node.name
    if isinstance(node, BehaviourNode):
        return default_leaf_name(node.behaviour)
    if isinstance(node, SubtreeRef):
        return node.subtree
    return root_of if root_of is not None else node.type


def build_tree(
    spec: VehicleSpec, subtree_name: str, registry: Any, context: LeafContext
) -> py_trees.behaviour.Behaviour:
    """Build the named subtree of ``spec`` as a py_trees tree.

    Args:
        spec: the vehicle spec holding ``behavior_trees``.
        subtree_name: a key of ``spec.behavior_trees``.
        registry: where leaves come from: a ``PluginHost``, its behaviour ``Registry`` or a mapping.
        context: given to every leaf factory (and to mission-time decorators for the clock).

    Returns:
        The root behaviour; call ``setup_with_descendants()`` (or ``BehaviourTree.setup``) before ticking.

    Raises:
        TreeBuildError: an unknown subtree or behaviour, or parameters a behaviour does not take; the
            message names the node's path in the spec and the subtrees it was reached through.
    """
    if subtree_name not in spec.behavior_trees:
        known = ", ".join(spec.behavior_trees) or "none declared"
        msg = f"unknown subtree {subtree_name!r} (known: {known})"
        raise TreeBuildError(msg)
    builder = _Builder(spec, behaviour_registry(registry), context)
    return builder.build(
        spec.behavior_trees[subtree_name],
        f"behavior_trees.{subtree_name}",
        [subtree_name],
        name=node_name(spec.behavior_trees[subtree_name], root_of=subtree_name),
    )


class _Builder:
    """One build: the spec, the leaf factories and the context shared by the leaves."""

    def __init__(self, spec: VehicleSpec, registry: BehaviourRegistry, context: LeafContext) -> None:
        self.spec = spec
        self.registry = registry
        self.context = context

    def build(self, node: TreeNode, path: str, trail: list[str], *, name: str) -> py_trees.behaviour.Behaviour:
        if isinstance(node, BehaviourNode):
            return self._leaf(node, path, trail, name)
        if isinstance(node, SubtreeRef):
            return self._inline(node, path, trail, name)
        if isinstance(node, CompositeNode):
            return self._composite(node, path, trail, name)
        return self._decorator(node, path, trail, name)

    def _where(self, path: str, trail: list[str]) -> str:
        through = f" (in {' > '.join(trail)})" if len(trail) > 1 else ""
        return f"{path}{through}"

    def _leaf(self, node: BehaviourNode, path: str, trail: list[str], name: str) -> py_trees.behaviour.Behaviour:
        factory = self.registry.get(node.behaviour)
        if factory is None:
            known = ", ".join(sorted(self.registry)) or "none registered"
            msg = f"{self._where(path, trail)}: unknown behaviour {node.behaviour!r} (known: {known})"
            raise TreeBuildError(msg)
        try:
            leaf = factory(name=name, context=self.context, **node.params)
        except TypeError as exc:
            given = ", ".join(sorted(node.params)) or "none"
            msg = f"{self._where(path, trail)}: behaviour {node.behaviour!r} rejects its params ({given}): {exc}"
            raise TreeBuildError(msg) from None
        except ValueError as exc:
            msg = f"{self._where(path, trail)}: behaviour {node.behaviour!r}: {exc}"
            raise TreeBuildError(msg) from None
        if not isinstance(leaf, py_trees.behaviour.Behaviour):
            msg = (
                f"{self._where(path, trail)}: behaviour {node.behaviour!r} made a {type(leaf).__name__}, "
                "not a py_trees Behaviour"
            )
            raise TreeBuildError(msg)
        return leaf

    def _inline(self, node: SubtreeRef, path: str, trail: list[str], name: str) -> py_trees.behaviour.Behaviour:
        if node.subtree not in self.spec.behavior_trees:
            known = ", ".join(self.spec.behavior_trees) or "none declared"
            msg = f"{self._where(path, trail)}: unknown subtree {node.subtree!r} (known: {known})"
            raise TreeBuildError(msg)
        if node.subtree in trail:
            msg = f"{self._where(path, trail)}: subtree cycle {' -> '.join([*trail, node.subtree])}"
            raise TreeBuildError(msg)
        target = self.spec.behavior_trees[node.subtree]
        # A reference with a name renames the inlined root; otherwise the root keeps its own name.
        inner = node.name or node_name(target, root_of=node.subtree)
        return self.build(target, f"behavior_trees.{node.subtree}", [*trail, node.subtree], name=inner)

    def _composite(self, node: CompositeNode, path: str, trail: list[str], name: str) -> py_trees.behaviour.Behaviour:
        children = [
            self.build(child, f"{path}.children.{i}", trail, name=node_name(child))
            for i, child in enumerate(node.children)
        ]
        if node.type == "sequence":
            return py_trees.composites.Sequence(name=name, memory=node.memory, children=children)
        if node.type == "selector":
            return py_trees.composites.Selector(name=name, memory=node.memory, children=children)
        policy: ParallelPolicy.Base = (
            ParallelPolicy.SuccessOnAll(synchronise=True)
            if node.policy == "success_on_all"
            else ParallelPolicy.SuccessOnOne()
        )
        return py_trees.composites.Parallel(name=name, policy=policy, children=children)

    def _decorator(self, node: DecoratorNode, path: str, trail: list[str], name: str) -> py_trees.behaviour.Behaviour:
        child = self.build(node.child, f"{path}.child", trail, name=node_name(node.child))
        d = py_trees.decorators
        if node.type == "retry":
            return d.Retry(name=name, child=child, num_failures=node.attempts)
        if node.type == "repeat":
            return d.Repeat(name=name, child=child, num_success=node.attempts)
        if node.type == "timeout":
            return MissionTimeout(
                name=name, child=child, duration=node.duration, clock=lambda: self.context.clock(), emit=self._emit
            )
        if node.type == "one_shot":
            return d.OneShot(name=name, child=child, policy=OneShotPolicy.ON_SUCCESSFUL_COMPLETION)
        simple: dict[str, type[py_trees.decorators.Decorator]] = {
            "inverter": d.Inverter,
            "success_is_failure": d.SuccessIsFailure,
            "failure_is_success": d.FailureIsSuccess,
            "running_is_failure": d.RunningIsFailure,
        }
        return simple[node.type](name=name, child=child)

    def _emit(self, level: str, text: str) -> None:
        # Looked up at call time: the executor may swap the context's sink between tasks.
        self.context.emit(level, text)


__all__ = [
    "BehaviourFactory",
    "BehaviourRegistry",
    "behaviour_registry",
    "build_tree",
    "default_leaf_name",
    "node_name",
]
