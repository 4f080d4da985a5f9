"""Assembles a manager for a vehicle: spec, trained model (one bundle), world, executor, session log and state."""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

from mmframework.fileio import FileLock
from mmframework.planning import ModelPlanner, Planner

from .manager import MissionManager
from .operator import Operator, ScriptedOperator
from .session_log import SessionLog
from .state import ManagerState

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.confidence.decision import DecisionPolicy, Scheme
    from mmframework.plugins import PluginHost

    from .runner import TaskRunner


@dataclass(frozen=True)
class SessionPaths:
    """Where a session keeps its files."""

    root: Path

    @property
    def state(self) -> Path:
        return self.root / "state.json"

    @property
    def log(self) -> Path:
        return self.root / "session.jsonl"

    @property
    def report(self) -> Path:
        return self.root / "report.json"

    @property
    def lock(self) -> Path:
        return self.root / "session.lock"


def open_manager(
    host: PluginHost,
    vehicle: str,
    *,
    session_dir: Path,
    operator: Operator | None = None,
    planner: Planner | None = None,
    scenario: Path | None = None,
    seed: int = 0,
    resume: bool = False,
    score: bool = True,
    realtime: bool = False,
    policy: DecisionPolicy | None = None,
    decision_scheme: Scheme | None = None,
    runner: TaskRunner | None = None,
) -> MissionManager:
    """A manager over the vehicle's world, ready for commands.

    Args:
        host: the plugin host.
        vehicle: vehicle name or spec path.
        session_dir: folder of the session log and the saved state.
        operator: who answers questions; default a scripted operator with no answers.
        planner: default the vehicle's trained planner (``mmf train`` first).
        scenario: world scenario file; None lets the plugin choose.
        seed: world and paraphrase seed.
        resume: restore memory, completed tasks and the queue saved in ``session_dir``.
        score: compute confidence.
        realtime: pace the executor in wall-clock time.
        policy: how plans are decided; default what the spec's ``confidence.decision`` selects (for the
            trained planner, its model folder's fitted decision and novelty index).
        decision_scheme: replaces the spec's ``confidence.decision`` (``mmf run --decision``).
        runner: run the tasks on this instead of an in-process world and executor (e.g. a ``LinkExecutor``
            to a live vehicle); its memory is the mission memory.

    Raises:
        InUseError: another process holds the session folder (its ``session.lock``); the lock is released
            by ``close()`` or when the process ends, however it ends.
    """
    paths = SessionPaths(session_dir)
    options = SessionOptions(
        operator, planner, scenario, seed, resume, score, realtime, policy, decision_scheme, runner
    )
    # One process per session folder: a second `mmf run --resume` would interleave the log and the state.
    lock = FileLock(paths.lock, f"session {session_dir}").acquire()
    try:
        manager = _assemble(host, vehicle, paths, options)
    except BaseException:
        lock.release()
        raise
    manager.on_close.append(lock.release)
    return manager


@dataclass(frozen=True)
class SessionOptions:
    """What ``open_manager`` was asked for, besides the vehicle and the folder (see its arguments)."""

    operator: Operator | None = None
    planner: Planner | None = None
    scenario: Path | None = None
    seed: int = 0
    resume: bool = False
    score: bool = True
    realtime: bool = False
    policy: DecisionPolicy | None = None
    decision_scheme: Scheme | None = None
    runner: TaskRunner | None = None


def _assemble(host: PluginHost, vehicle: str, paths: SessionPaths, options: SessionOptions) -> MissionManager:
    from mmframework.bt.executor import Executor
    from mmframework.memory import MissionMemory

    entry = host.vehicle(vehicle)
    spec = entry.spec
    if options.decision_scheme is not None:
        confidence = spec.confidence.model_copy(update={"decision": options.decision_scheme})
        spec = spec.model_copy(update={"confidence": confidence})
        entry = replace(entry, spec=spec)
    # A broken state file fails before the model loads.
    saved = ManagerState.load(paths.state) if options.resume else None
    planner, policy = _planner_and_policy(entry, options)
    executor: TaskRunner
    if options.runner is not None:
        executor = options.runner
    else:
        world = entry.make_world(options.scenario, options.seed)
        executor = Executor(entry, world, MissionMemory(spec), realtime=options.realtime)
    if not options.resume and paths.log.exists():
        # A new session starts a new log; the old one is kept beside it.
        paths.log.rename(paths.root / f"session-{int(time.time())}.jsonl")
    manager = MissionManager(
        spec,
        planner,
        executor,
        options.operator or ScriptedOperator(),
        observe=host.observe_manager_event,
        log=SessionLog(paths.log),
        state_path=paths.state,
        score=options.score,
        policy=policy,
    )
    if saved is not None:
        try:
            manager.restore(saved)
        except BaseException:
            manager.close()  # the session log is open already
            raise
    return manager


def _planner_and_policy(vehicle: Vehicle, options: SessionOptions) -> tuple[Planner, DecisionPolicy]:
    """The session's planner and its policy: the vehicle's trained model as one bundle, unless one was given."""
    from mmframework.confidence.decision import policy_for

    spec = vehicle.spec
    if options.planner is None:
        from mmframework.trained import load_trained

        trained = load_trained(vehicle)
        planner = ModelPlanner(vehicle, trained.model, seed=options.seed, novelty=trained.novelty)
        return planner, options.policy or trained.policy
    if options.policy is not None:
        return options.planner, options.policy
    folder = None
    deciding = spec
    if spec.confidence.decision == "fitted":
        # A caller that loaded the model itself (the Zeno experiment): the fit and the novelty index of the
        # spec's cached model. A caller with another model folder passes ``policy`` and its planner's novelty.
        from mmframework.confidence.novelty import stored_novelty_index
        from mmframework.store import find_adapter

        folder = find_adapter(spec)
        if folder is not None and isinstance(options.planner, ModelPlanner) and options.planner.novelty is None:
            options.planner.novelty = stored_novelty_index(folder, spec.vehicle.name)
    elif spec.confidence.novelty_limit == "fitted":
        # A planner given without its model folder or policy has no novelty index the stored limit belongs
        # to (its similarity is unknown): the thesis's CS rule decides alone.
        unlimited = spec.confidence.model_copy(update={"novelty_limit": None})
        deciding = spec.model_copy(update={"confidence": unlimited})
    return options.planner, policy_for(deciding, folder)
