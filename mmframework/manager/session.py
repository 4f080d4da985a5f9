"""Assembles a manager for a vehicle: spec, trained planner, world, executor, session log and state."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .manager import MissionManager
from .operator import Operator, ScriptedOperator
from .planning import ModelPlanner, Planner
from .session_log import SessionLog
from .state import ManagerState

if TYPE_CHECKING:
    from mmframework.confidence.decision import DecisionPolicy, Scheme
    from mmframework.confidence.novelty import NoveltyIndex
    from mmframework.plugins import PluginHost
    from mmframework.spec.models import VehicleSpec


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


def model_novelty(spec: VehicleSpec, host: PluginHost, folder: Path) -> NoveltyIndex:
    """The novelty index of the model in ``folder``; a model trained before novelty existed gets it now.

    Its training split is rebuilt as the model was trained (the overrides in its metadata), so the index is
    the one training would have stored.
    """
    from mmframework.confidence.novelty import novelty_index_for
    from mmframework.dataset import build_dataset
    from mmframework.training import apply_overrides, read_metadata, trained_overrides

    def training_records() -> list[Any]:
        trained = apply_overrides(spec, trained_overrides(read_metadata(folder)))
        return list(build_dataset(trained, host=host).train)

    return novelty_index_for(folder, training_records)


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
    """
    from mmframework.bt.executor import Executor
    from mmframework.memory import MissionMemory

    spec = host.load_vehicle(vehicle)
    if decision_scheme is not None:
        spec = spec.model_copy(update={"confidence": spec.confidence.model_copy(update={"decision": decision_scheme})})
    if planner is None:
        from mmframework.confidence.decision import policy_for
        from mmframework.training import find_adapter, load_planner

        folder = find_adapter(spec)
        model = load_planner(spec, host, adapter=folder)
        assert folder is not None  # load_planner found the folder, or raised
        novelty = model_novelty(spec, host, folder)
        planner = ModelPlanner(spec, host, model, seed=seed, novelty=novelty)
        policy = policy or policy_for(spec, folder)
    elif policy is None:
        from mmframework.confidence.decision import policy_for

        folder = None
        if spec.confidence.decision == "fitted":
            # A caller that loaded the model itself (the Zeno experiment): the fit and the novelty index of the
            # spec's cached model. A caller with another model folder passes ``policy`` and its planner's novelty.
            from mmframework.training import find_adapter

            folder = find_adapter(spec)
            if folder is not None and isinstance(planner, ModelPlanner) and planner.novelty is None:
                planner.novelty = model_novelty(spec, host, folder)
        policy = policy_for(spec, folder)
    world = host.make_world(spec, scenario, seed)
    memory = MissionMemory(spec)
    executor = Executor(spec, host, world, memory, realtime=realtime)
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
        policy=policy,
    )
    if saved is not None:
        try:
            manager.restore(saved)
        except BaseException:
            manager.close()  # the session log is open already
            raise
    return manager
