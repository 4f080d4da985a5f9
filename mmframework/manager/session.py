"""Assembles a manager for a vehicle: spec, trained planner, world, executor, session log and state."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from mmframework.fileio import FileLock

from .manager import MissionManager
from .operator import Operator, ScriptedOperator
from .planning import ModelPlanner, Planner
from .session_log import SessionLog
from .state import ManagerState

if TYPE_CHECKING:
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
    # One process per session folder: a second `mmf run --resume` would interleave the log and the state.
    lock = FileLock(paths.lock, f"session {session_dir}").acquire()
    try:
        manager = _assemble(
            host,
            vehicle,
            paths,
            operator,
            planner,
            scenario,
            seed,
            resume,
            score,
            realtime,
            policy,
            decision_scheme,
            runner,
        )
    except BaseException:
        lock.release()
        raise
    manager.on_close.append(lock.release)
    return manager


def _assemble(
    host: PluginHost,
    vehicle: str,
    paths: SessionPaths,
    operator: Operator | None,
    planner: Planner | None,
    scenario: Path | None,
    seed: int,
    resume: bool,
    score: bool,
    realtime: bool,
    policy: DecisionPolicy | None,
    decision_scheme: Scheme | None,
    runner: TaskRunner | None,
) -> MissionManager:
    from mmframework.bt.executor import Executor
    from mmframework.memory import MissionMemory

    spec = host.load_vehicle(vehicle)
    if decision_scheme is not None:
        spec = spec.model_copy(update={"confidence": spec.confidence.model_copy(update={"decision": decision_scheme})})
    saved = ManagerState.load(paths.state) if resume else None  # a broken state file fails before the model loads
    if planner is None:
        from mmframework.confidence.decision import policy_for
        from mmframework.confidence.novelty import stored_novelty_index
        from mmframework.store import find_adapter, load_planner

        folder = find_adapter(spec)
        model = load_planner(spec, host, adapter=folder)
        assert folder is not None  # load_planner found the folder, or raised
        novelty = stored_novelty_index(folder, spec.vehicle.name)
        planner = ModelPlanner(spec, host, model, seed=seed, novelty=novelty)
        policy = policy or policy_for(spec, folder)
    elif policy is None:
        from mmframework.confidence.decision import policy_for

        folder = None
        deciding = spec
        if spec.confidence.decision == "fitted":
            # A caller that loaded the model itself (the Zeno experiment): the fit and the novelty index of the
            # spec's cached model. A caller with another model folder passes ``policy`` and its planner's novelty.
            from mmframework.confidence.novelty import stored_novelty_index
            from mmframework.store import find_adapter

            folder = find_adapter(spec)
            if folder is not None and isinstance(planner, ModelPlanner) and planner.novelty is None:
                planner.novelty = stored_novelty_index(folder, spec.vehicle.name)
        elif spec.confidence.novelty_limit == "fitted":
            # A planner given without its model folder or policy has no novelty index the stored limit belongs
            # to (its similarity is unknown): the thesis's CS rule decides alone.
            unlimited = spec.confidence.model_copy(update={"novelty_limit": None})
            deciding = spec.model_copy(update={"confidence": unlimited})
        policy = policy_for(deciding, folder)
    executor: TaskRunner
    if runner is not None:
        executor = runner
    else:
        world = host.make_world(spec, scenario, seed)
        executor = Executor(spec, host, world, MissionMemory(spec), realtime=realtime)
    if not resume and paths.log.exists():
        # A new session starts a new log; the old one is kept beside it.
        paths.log.rename(paths.root / f"session-{int(time.time())}.jsonl")
    manager = MissionManager(
        spec,
        planner,
        executor,
        operator or ScriptedOperator(),
        host=host,
        log=SessionLog(paths.log),
        state_path=paths.state,
        score=score,
        policy=policy,
    )
    if saved is not None:
        try:
            manager.restore(saved)
        except BaseException:
            manager.close()  # the session log is open already
            raise
    return manager
