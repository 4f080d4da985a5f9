"""The real BehaviorTree.CPP as the oracle of an export: replay py_trees runs on BT.CPP and compare.

``TraceRecorder`` runs tasks on an ``Executor`` and records, for every leaf tick, which leaf (its index in
depth-first order, subtrees inlined) returned which status. ``replay_on_btcpp`` hands the exported XML and
those traces to ``mmf-btcpp-check`` (built by ``make setup-btcpp`` from BT.CPP's own sources): BT.CPP
creates each task's tree with leaves that return the recorded statuses, and its own control nodes decide
which leaf is ticked next and how the tree ends. ``compare`` lists where the two disagree::

    recorder = TraceRecorder(executor)
    runs = [recorder.run_task(tag) for tag in tags]
    assert compare(runs, replay_on_btcpp(checker, xml_file, runs, tmp_path)) == []
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import py_trees

from mmframework.spec.models import BehaviourNode, CompositeNode, DecoratorNode, SubtreeRef

if TYPE_CHECKING:
    from mmframework.bt.executor import Executor
    from mmframework.spec.models import TreeNode, VehicleSpec

CHECKER_NAME = "mmf-btcpp-check"
CHECKER_ENV = "MMF_BTCPP_CHECKER"
MISSING_NOTE = "btcpp-missing.txt"
_LETTERS = {"SUCCESS": "S", "FAILURE": "F", "RUNNING": "R"}


def checker_path() -> Path | None:
    """The built checker: ``$MMF_BTCPP_CHECKER``, else ``mmf-btcpp-check`` beside this Python; None if absent."""
    named = os.environ.get(CHECKER_ENV)
    path = Path(named) if named else Path(sys.prefix) / "bin" / CHECKER_NAME
    return path if path.is_file() and os.access(path, os.X_OK) else None


def checker_missing_reason() -> str:
    """Why there is no checker, as ``make setup-btcpp`` last said."""
    note = Path(sys.prefix) / MISSING_NOTE
    said = note.read_text(encoding="utf-8").strip() if note.is_file() else "make setup-btcpp has not run"
    return f"the BT.CPP checker {CHECKER_NAME} is not built: {said}"


@dataclass(frozen=True)
class LeafTick:
    """One tick of one leaf: its depth-first index, registered behaviour and the status it returned."""

    index: int
    behaviour: str
    status: str


@dataclass
class TracedRun:
    """One task run: the tag (its BehaviorTree's ID), every leaf tick in order, and how the tree ended."""

    tag: str
    ticks: list[LeafTick] = field(default_factory=list)
    status: str = ""


def spec_leaves(spec: VehicleSpec, subtree: str) -> list[BehaviourNode]:
    """The leaves of a subtree in depth-first order, references inlined: the index both sides agree on."""
    return list(_leaves(spec, spec.behavior_trees[subtree]))


def _leaves(spec: VehicleSpec, node: TreeNode) -> Iterator[BehaviourNode]:
    if isinstance(node, BehaviourNode):
        yield node
    elif isinstance(node, SubtreeRef):
        yield from _leaves(spec, spec.behavior_trees[node.subtree])
    elif isinstance(node, CompositeNode):
        for child in node.children:
            yield from _leaves(spec, child)
    elif isinstance(node, DecoratorNode):
        yield from _leaves(spec, node.child)


class _LeafVisitor(py_trees.visitors.VisitorBase):
    """Notes every leaf tick of one tree into the recorder's current run."""

    def __init__(self, recorder: TraceRecorder, leaves: Mapping[Any, tuple[int, str]]) -> None:
        super().__init__(full=False)
        self.recorder = recorder
        self.leaves = leaves

    def run(self, behaviour: py_trees.behaviour.Behaviour) -> None:
        found = self.leaves.get(behaviour.id)
        run = self.recorder.current
        if found is not None and run is not None:
            run.ticks.append(LeafTick(found[0], found[1], behaviour.status.value))


class TraceRecorder:
    """Runs tasks on an executor and records every leaf tick (see the module docstring).

    Args:
        executor: the executor whose trees are traced; its tasks run as usual.
    """

    def __init__(self, executor: Executor) -> None:
        self.executor = executor
        self.current: TracedRun | None = None
        self._traced: set[int] = set()

    def run_task(self, tag: str, params: Mapping[str, Any] | None = None) -> TracedRun:
        """Run ``tag`` on the executor and return its trace (the task's status as the tree's final status)."""
        tree = self.executor.tree(tag)
        if id(tree) not in self._traced:
            self._traced.add(id(tree))
            tree.add_visitor(_LeafVisitor(self, self._leaf_index(tree, self.executor.subtree_of(tag))))
        self.current = TracedRun(tag)
        try:
            result = self.executor.run_task(tag, params)
        finally:
            run, self.current = self.current, None
        run.status = result.status
        return run

    def _leaf_index(self, tree: py_trees.trees.BehaviourTree, subtree: str) -> dict[Any, tuple[int, str]]:
        nodes = [
            n
            for n in tree.root.iterate()
            if not isinstance(n, (py_trees.composites.Composite, py_trees.decorators.Decorator))
        ]
        leaves = spec_leaves(self.executor.spec, subtree)
        if len(nodes) != len(leaves):
            msg = f"subtree {subtree!r}: py_trees built {len(nodes)} leaves, the spec has {len(leaves)}"
            raise AssertionError(msg)
        # iterate() is post-order, which keeps the leaves' left-to-right order of the pre-order walk.
        return {node.id: (i, leaf.behaviour) for i, (node, leaf) in enumerate(zip(nodes, leaves, strict=True))}


def trace_text(runs: Sequence[TracedRun]) -> str:
    """The checker's trace file: each leaf's statuses in order, run by run (tools/btcpp/checker.cpp)."""
    lines: list[str] = []
    for run in runs:
        statuses: dict[int, tuple[str, list[str]]] = {}
        for tick in run.ticks:
            statuses.setdefault(tick.index, (tick.behaviour, []))[1].append(_LETTERS[tick.status])
        lines.append(f"run\t{run.tag}")
        lines += [f"leaf\t{i}\t{b}\t{''.join(s)}" for i, (b, s) in sorted(statuses.items())]
        lines.append("end")
    return "\n".join(lines) + "\n"


class CheckerError(AssertionError):
    """The checker refused the file or the trace (BT.CPP's message is in it)."""


def run_checker(checker: Path, xml_file: Path, trace_file: Path | None = None) -> str:
    """The checker's standard output.

    Raises:
        CheckerError: a non-zero exit; the message carries BT.CPP's error.
    """
    args = [str(checker), str(xml_file), *([str(trace_file)] if trace_file is not None else [])]
    done = subprocess.run(args, capture_output=True, text=True, check=False, timeout=300)
    if done.returncode != 0:
        msg = f"{CHECKER_NAME} {xml_file.name} failed ({done.returncode}): {done.stderr.strip() or done.stdout[-500:]}"
        raise CheckerError(msg)
    return done.stdout


def replay_on_btcpp(checker: Path, xml_file: Path, runs: Sequence[TracedRun], work: Path) -> list[TracedRun]:
    """What BT.CPP ticks for each run when its leaves replay the recorded statuses."""
    trace = work / f"{xml_file.stem}.trace.tsv"
    trace.write_text(trace_text(runs), encoding="utf-8")
    return parse_replay(run_checker(checker, xml_file, trace))


def parse_replay(output: str) -> list[TracedRun]:
    """The checker's ``run``/``tick``/``status`` lines as runs."""
    runs: list[TracedRun] = []
    for line in output.splitlines():
        fields = line.split("\t")
        if fields[0] == "run":
            runs.append(TracedRun(fields[1]))
        elif fields[0] == "tick":
            runs[-1].ticks.append(LeafTick(int(fields[1]), fields[2], fields[4]))
        elif fields[0] == "status":
            runs[-1].status = fields[1]
    return runs


def compare(py_trees_runs: Sequence[TracedRun], btcpp_runs: Sequence[TracedRun]) -> list[str]:
    """Where BT.CPP ticked other leaves, in another order or to another final status; empty when they agree."""
    if [r.tag for r in py_trees_runs] != [r.tag for r in btcpp_runs]:
        return [f"runs differ: {[r.tag for r in py_trees_runs]} vs {[r.tag for r in btcpp_runs]}"]
    problems: list[str] = []
    for ours, theirs in zip(py_trees_runs, btcpp_runs, strict=True):
        mine = [(t.index, t.behaviour, t.status) for t in ours.ticks]
        other = [(t.index, t.behaviour, t.status) for t in theirs.ticks]
        if mine != other:
            at = next(
                (i for i, (a, b) in enumerate(zip(mine, other, strict=False)) if a != b), min(len(mine), len(other))
            )
            problems.append(
                f"{ours.tag!r}: leaf tick {at} differs: py_trees {mine[at] if at < len(mine) else 'none'}, "
                f"BT.CPP {other[at] if at < len(other) else 'none'} ({len(mine)} vs {len(other)} ticks)"
            )
        if ours.status != theirs.status:
            problems.append(f"{ours.tag!r}: py_trees ended {ours.status}, BT.CPP {theirs.status}")
    return problems


__all__ = [
    "CHECKER_ENV",
    "CHECKER_NAME",
    "CheckerError",
    "LeafTick",
    "TraceRecorder",
    "TracedRun",
    "checker_missing_reason",
    "checker_path",
    "compare",
    "parse_replay",
    "replay_on_btcpp",
    "run_checker",
    "spec_leaves",
    "trace_text",
]
