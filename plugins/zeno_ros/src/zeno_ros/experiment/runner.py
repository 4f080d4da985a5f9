"""One session through each manager: the SLM mission manager and the rule-based `mmf send` operator.

Both run on a fresh Zeno world with the same seed, so a mission that fails in execution fails for both; the
SLM manager is the real ``MissionManager`` over the trained planner, the real trees and the simulator.
"""

from __future__ import annotations

import io
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mmframework.planner.plan import Plan

from .operator import TaskOperator
from .resources import ResourceSampler, ResourceUsage

if TYPE_CHECKING:
    from mmframework.manager_events import ManagerEvent
    from mmframework.planner.backend import PlannerModel
    from mmframework.plugins import PluginHost
    from mmframework.spec.models import VehicleSpec

    from .sessions import Session, TaskList

VEHICLE = "zeno_ros"
DECISIONS = frozenset({"plan", "repeat", "replan", "task_result"})
"""Manager events after which the next mission is known; dispatch latency is measured from the last one."""


@dataclass
class PlanSample:
    """One planner response and its scores (thesis tables 3-5 count every response)."""

    kind: str
    plan: str
    cs: float | None
    oc: float | None
    src: float | None


@dataclass
class StepResult:
    """What one manager did with one operator turn.

    Attributes:
        task: task id.
        command: the operator's words (the SLM manager) or the tags sent (rule-based).
        feasible: whether the task counts in the success rate.
        expected: the plan meant.
        plan: the plan the manager accepted first (SLM) or the first tags sent (rule-based).
        status: the manager's outcome status, or ``done`` / ``failed`` for the rule-based operator.
        success: the task was served: the right plan, and its missions succeeded (plan B included).
        blame: for a failed task: ``slm`` (a wrong mission was chosen) or ``both`` (the right missions failed).
        missions: every mission run, ``tag:STATUS``.
        commands: messages the operator sent for this task (commands, plus answers for the SLM).
        questions: questions the manager asked.
        plans: every planner response for the task.
    """

    task: str
    command: str
    feasible: bool
    expected: list[str]
    plan: list[str]
    status: str
    success: bool
    blame: str | None
    missions: list[str]
    commands: int
    questions: list[dict[str, str]] = field(default_factory=list)
    plans: list[PlanSample] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        """JSON form."""
        return {
            "task": self.task,
            "command": self.command,
            "feasible": self.feasible,
            "expected": self.expected,
            "plan": self.plan,
            "status": self.status,
            "success": self.success,
            "blame": self.blame,
            "missions": self.missions,
            "commands": self.commands,
            "questions": self.questions,
            "plans": [p.__dict__ for p in self.plans],
        }


@dataclass
class SessionResult:
    """One session through one manager."""

    session: str
    set_name: str
    operator: str
    manager: str
    steps: list[StepResult]
    usage: ResourceUsage
    latencies_ms: list[float]
    seconds: float

    @property
    def commands_sent(self) -> int:
        """Messages the operator sent (commands and answers)."""
        return sum(s.commands for s in self.steps)

    @property
    def missions_run(self) -> int:
        """Missions the vehicle performed."""
        return sum(len(s.missions) for s in self.steps)

    def to_dict(self) -> dict[str, Any]:
        """JSON form."""
        return {
            "session": self.session,
            "set": self.set_name,
            "operator": self.operator,
            "manager": self.manager,
            "commands_sent": self.commands_sent,
            "missions_run": self.missions_run,
            "seconds": round(self.seconds, 3),
            "usage": self.usage.to_dict(),
            "latencies_ms": [round(x, 3) for x in self.latencies_ms],
            "steps": [s.to_dict() for s in self.steps],
        }


def _ok_status(expected: tuple[str, ...], skip: str) -> str:
    if expected == (skip,):
        return "skipped"
    if expected == ("stop_mission",):
        return "stopped"
    return "done"


def run_slm_session(
    host: PluginHost,
    spec: VehicleSpec,
    model: PlannerModel,
    session: Session,
    tasks: TaskList,
    *,
    folder: Path,
    seed: int,
    model_dir: Path | None = None,
) -> SessionResult:
    """Play ``session`` through the SLM mission manager (planner, confidence, dialogue, re-planning).

    With ``model_dir`` (the model's folder) the manager decides as the vehicle ships: its novelty index and the
    policy the spec selects for that folder.
    """
    from mmframework.confidence.decision import policy_for
    from mmframework.confidence.novelty import NoveltyIndex
    from mmframework.manager.session import open_manager
    from mmframework.planning import ModelPlanner

    from ..world import ZenoWorld

    operator = TaskOperator(session.operator)
    # A folder without a novelty index (a test's lookup model) leaves the thesis's CS rule to decide alone.
    novelty = NoveltyIndex.load(model_dir) if model_dir is not None else None
    planner = ModelPlanner(host.vehicle_for(spec), model, seed=seed, novelty=novelty)
    policy = policy_for(spec, model_dir) if novelty is not None else None
    manager = open_manager(
        host, VEHICLE, session_dir=folder, planner=planner, operator=operator, seed=seed, policy=policy
    )
    decided = [time.perf_counter()]
    latencies: list[float] = []
    samples: list[PlanSample] = []

    def seen(event: ManagerEvent) -> None:
        if event.kind in DECISIONS:
            decided.append(time.perf_counter())
        if event.kind == "plan":
            d = event.data
            samples.append(PlanSample(str(d["prompt_kind"]), str(d["text"]), d.get("cs"), d.get("oc"), d.get("src")))

    manager.on_event = seen
    world = manager.executor.world
    if not isinstance(world, ZenoWorld):
        msg = f"the zeno_ros experiment runs on a ZenoWorld, got {type(world).__name__}"
        raise TypeError(msg)
    begin = world.begin_mission

    def timed_begin(tag: str) -> Any:
        # The SIMM message reaching the vehicle: what the thesis's /send_mission latency measures.
        latencies.append(1000.0 * (time.perf_counter() - decided[-1]))
        return begin(tag)

    setattr(world, "begin_mission", timed_begin)  # noqa: B010 - instance attribute over the bound method
    skip = spec.manager.skip_tag
    steps: list[StepResult] = []
    started = time.perf_counter()
    with manager, ResourceSampler() as sampler:
        for step in session.steps:
            operator.step = step
            asked = len(operator.answers)
            first_sample = len(samples)
            outcome = manager.handle(step.command)
            plans = samples[first_sample:]
            answers = operator.answers[asked:]
            replans = [p for p in plans if p.kind == "failure"]
            missions = [f"{t.tag}:{t.status}" for t in outcome.tasks]
            expected = step.task.expect
            plan_ok = tuple(outcome.plan) == expected
            executed_ok = outcome.status == _ok_status(expected, skip)
            success = plan_ok and executed_ok
            blame = None
            if not success:
                failed = [t.tag for t in outcome.tasks if t.status != "SUCCESS"]
                plan_b_ok = all(
                    Plan.parse(r.plan).tags == tasks.plan_b.get(tag, ())
                    for r, tag in zip(replans, failed, strict=False)
                )
                blame = "both" if plan_ok and plan_b_ok and failed else "slm"
            steps.append(
                StepResult(
                    task=step.task.id,
                    command=step.command,
                    feasible=step.task.feasible,
                    expected=list(expected),
                    plan=list(outcome.plan),
                    status=outcome.status,
                    success=success,
                    blame=blame,
                    missions=missions,
                    commands=1 + len(answers),
                    questions=[{"kind": a.kind, "question": a.question, "answer": a.answer} for a in answers],
                    plans=plans,
                )
            )
    assert sampler.usage is not None
    return SessionResult(
        session.name,
        session.set_name,
        session.operator.name,
        "slm",
        steps,
        sampler.usage,
        latencies,
        time.perf_counter() - started,
    )


def run_rule_based_session(
    host: PluginHost, spec: VehicleSpec, session: Session, tasks: TaskList, *, folder: Path, seed: int
) -> SessionResult:
    """Play ``session`` as an operator who sends missions.yaml tags with `mmf send` (its code path).

    The operator sends each task's tags; after a failed mission with a plan B in ``tasks.plan_b`` they send
    plan B, once per failure, as the operators of thesis 7.3.2 did.
    """
    from mmframework.manager.mission_loop import SendTranscript, memory_lines, rule_based_runtime
    from mmframework.memory import MissionMemory

    vehicle = host.vehicle_for(spec)
    world = vehicle.make_world(None, seed)
    if world is None:
        msg = f"no plugin makes a world for {spec.vehicle.name!r}"
        raise TypeError(msg)
    # Carried from one `mmf send` to the next, as the operator's vehicle keeps it.
    memory = MissionMemory(spec.model_copy(update={"operations": vehicle.operations()}))
    transcript = io.StringIO()

    def say(line: str) -> None:
        transcript.write(line + "\n")

    told = SendTranscript(say)
    steps: list[StepResult] = []
    started = time.perf_counter()
    with ResourceSampler() as sampler:
        for step in session.steps:
            missions: list[str] = []
            commands = 0
            served = True
            queue = [list(c) for c in step.task.rule_based]
            retried: set[str] = set()
            while queue:
                tags = queue.pop(0)
                commands += 1
                transcript.write(f"$ mmf send zeno_ros {' '.join(repr(t) for t in tags)}\n")
                # What `mmf send` does and prints, without its bag and map: a fresh executor per command.
                runtime = rule_based_runtime(vehicle, world, memory=memory)
                results = runtime.run_queue(runtime.queue_for(tags, told), told)
                for line in memory_lines(memory):
                    say(line)
                missions += [f"{r.tag}:{r.status}" for r in results]
                failed = [r.tag for r in results if not r.succeeded]
                if failed:
                    plan_b = tasks.plan_b.get(failed[0])
                    if plan_b is not None and failed[0] not in retried:
                        retried.add(failed[0])
                        queue.insert(0, list(plan_b))
                    else:
                        served = False
            steps.append(
                StepResult(
                    task=step.task.id,
                    command=" | ".join(", ".join(c) for c in step.task.rule_based),
                    feasible=step.task.feasible,
                    expected=list(step.task.expect),
                    plan=list(step.task.rule_based[0]),
                    status="done" if served else "failed",
                    success=served,
                    blame=None if served else "both",
                    missions=missions,
                    commands=commands,
                )
            )
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "rule_based.txt").write_text(transcript.getvalue(), encoding="utf-8")
    assert sampler.usage is not None
    return SessionResult(
        session.name,
        session.set_name,
        session.operator.name,
        "rule_based",
        steps,
        sampler.usage,
        [],
        time.perf_counter() - started,
    )


__all__ = ["PlanSample", "SessionResult", "StepResult", "run_rule_based_session", "run_slm_session"]
