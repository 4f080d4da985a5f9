"""Assembles a manager for a vehicle: spec, trained planner, world, executor, session log and state."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from .manager import MissionManager
from .operator import Operator, ScriptedOperator
from .planning import ModelPlanner, Planner
from .session_log import SessionLog
from .state import ManagerState

if TYPE_CHECKING:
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
        runner: run the tasks on this instead of an in-process world and executor (e.g. a ``LinkExecutor``
            to a live vehicle); its memory is the mission memory.
    """
    from mmframework.bt.executor import Executor
    from mmframework.memory import MissionMemory

    spec = host.load_vehicle(vehicle)
    if planner is None:
        from mmframework.training import load_planner

        planner = ModelPlanner(spec, host, load_planner(spec, host), seed=seed)
    executor: TaskRunner
    if runner is not None:
        executor = runner
    else:
        world = host.make_world(spec, scenario, seed)
        executor = Executor(spec, host, world, MissionMemory(spec), realtime=realtime)
    paths = SessionPaths(session_dir)
    saved = ManagerState.load(paths.state) if resume else None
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
    )
    if saved is not None:
        try:
            manager.restore(saved)
        except BaseException:
            manager.close()  # the session log is open already
            raise
    return manager
