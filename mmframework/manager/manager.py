"""The manager loop of thesis figure 3.

A command is planned with the filtered context; the decision (``confidence.decision``) says whether the plan
runs, asks or is skipped: undeclared tags, a low confidence or a novel request start the clarification
dialogue; a plan that repeats a completed task asks first; ``skip`` does nothing; an operation declared
``confirm`` asks right before it runs; queued tasks run on the behavior-tree executor, and a failed task
re-plans automatically with the failure context. Every step goes to the session log and to the plugins'
``observe_manager_event`` hook.
"""

from __future__ import annotations

import contextlib
import dataclasses
import threading
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mmframework.confidence.decision import Decision, DecisionPolicy, decide, thesis_policy
from mmframework.errors import MmfError, shorten
from mmframework.manager_events import EventKind, ManagerEvent
from mmframework.planner.plan import Plan
from mmframework.planning import Planner, PlanOutcome, PlanRequest
from mmframework.prompts.inputs import Clarification, FailureContext, RepeatAnswer
from mmframework.world import Snapshots, snapshot

from .mission_loop import MissionRuntime
from .operator import Operator, Question, is_affirmative, is_plain_confirmation
from .state import ManagerState, PendingTask

if TYPE_CHECKING:
    from mmframework.bt.executor import TaskResult
    from mmframework.spec.models import VehicleSpec

    from .runner import TaskRunner
    from .session_log import SessionLog

STOP_WORDS = frozenset({"stop", "abort"})


@dataclass
class CommandOutcome:
    """What one operator command led to.

    Attributes:
        command: the command as typed.
        status: ``done`` (every task succeeded or was skipped), ``failed`` (a task failed after the allowed
            re-plans), ``stopped``, ``rephrase`` (dialogue rounds used up), ``skipped`` (plan was ``skip``) or
            ``unknown`` (a task may still run on the vehicle and the operator chose not to re-plan).
        plan: the accepted plan (tags), empty when none was accepted.
        confidence: CS of the accepted plan, in percent.
        clarifications: dialogue rounds asked.
        repeat_asked: whether the repeat-mission question was asked.
        replans: automatic re-plans after failures.
        tasks: results of the tasks run, in order.
        plans: every plan made for the command, with its decision.
        declined: confirm-always tasks the operator said no to (dropped).
    """

    command: str
    status: str = "done"
    plan: tuple[str, ...] = ()
    confidence: float | None = None
    clarifications: int = 0
    repeat_asked: bool = False
    replans: int = 0
    tasks: list[TaskResult] = field(default_factory=list)
    plans: list[PlanOutcome] = field(default_factory=list)
    declined: list[str] = field(default_factory=list)

    @property
    def decision(self) -> Decision | None:
        """The decision on the last plan of the command's dialogue (None before any plan)."""
        return self.plans[-1].decision if self.plans else None

    def to_dict(self) -> dict[str, Any]:
        return {
            "command": self.command,
            "status": self.status,
            "plan": list(self.plan),
            "confidence": self.confidence,
            "clarifications": self.clarifications,
            "repeat_asked": self.repeat_asked,
            "replans": self.replans,
            "tasks": [{"tag": t.tag, "status": t.status, "reason": t.reason} for t in self.tasks],
            "decisions": [p.decision.action for p in self.plans if p.decision is not None],
            "declined": list(self.declined),
        }


class MissionManager:
    """A library object; the CLI chat and scripted sessions are thin layers over it.

    Args:
        spec: the vehicle spec (its ``manager`` and ``confidence`` sections).
        planner: plans prompt requests and scores them.
        executor: runs tasks on the world; its memory is the mission memory.
        operator: answers clarification and repeat questions.
        observe: called with every event (``PluginHost.observe_manager_event``, every plugin's hook); None
            observes nothing.
        log: the session log; None keeps no log.
        state_path: where memory, completed tasks and the queue are saved after every task.
        on_event: also called with every event (the terminal chat prints from it).
        score: compute confidence (OC, SRC, CS); off treats every declared plan as confident.
        policy: how plans are decided; default the thesis's scheme with the spec's beta and threshold.
    """

    def __init__(
        self,
        spec: VehicleSpec,
        planner: Planner,
        executor: TaskRunner,
        operator: Operator,
        *,
        observe: Callable[[ManagerEvent], None] | None = None,
        log: SessionLog | None = None,
        state_path: Path | None = None,
        on_event: Callable[[ManagerEvent], None] | None = None,
        score: bool = True,
        policy: DecisionPolicy | None = None,
    ) -> None:
        self.spec = spec
        self.policy = policy or thesis_policy(spec)
        self.planner = planner
        self.executor = executor
        self.operator = operator
        self.observe = observe
        self.log = log
        self.state_path = state_path
        self.on_event = on_event
        self.score = score
        self.memory = executor.memory
        # Aliases, stop messages, stop requests and completed tasks: the loop `mmf send` runs too.
        self.runtime = MissionRuntime(executor, completed_field=spec.manager.completed_field)
        self.completed: list[str] = []
        self.pending: deque[PendingTask] = deque()
        self._stop = threading.Event()
        # One event at a time: the session log's lines and the observers' order stay whole.
        self._emitting = threading.RLock()
        self.stop_after_ticks: int | None = None
        # Run by close() after the log: open_manager releases the session's lock file here.
        self.on_close: list[Callable[[], None]] = []
        # Called on the manager's thread before every tick of a running task (the web console's live view).
        self.on_tick: Callable[[], None] | None = None

    # ------------------------------------------------------------------ events and state

    def emit(self, event_kind: EventKind, /, **data: Any) -> None:
        """Record one manager step; safe from another thread (a live link's watch reports a lost link)."""
        with self._emitting:
            event = ManagerEvent(event_kind, data)
            if self.log is not None:
                self.log.write(event)
            if self.observe is not None:
                self.observe(event)
            if self.on_event is not None:
                self.on_event(event)

    def save_state(self) -> None:
        """Persist memory, completed tasks and the queue (atomic)."""
        if self.state_path is not None:
            # A simulated world keeps knowledge outside the memory (where the buoys are); worlds that can
            # snapshot themselves are saved too, so a resumed session finds the same world.
            saved_world = snapshot(self.executor.world)
            state = ManagerState(self.memory.as_dict(), list(self.completed), list(self.pending), saved_world)
            state.save(self.state_path)

    def restore(self, state: ManagerState) -> None:
        """Take memory, completed tasks and the queue from a saved state."""
        self.memory.reset()
        self.memory.update(state.memory, source="saved state")
        self.completed = list(state.completed)
        self.pending = deque(state.pending)
        world = self.executor.world
        if state.world is not None and isinstance(world, Snapshots):
            try:
                world.restore(state.world)
            except (KeyError, TypeError, ValueError) as exc:  # a hand-edited or older state file
                raise MmfError(f"{self.state_path}: the saved world does not fit this world ({exc!r})") from None
        self.emit("resume", memory=state.memory, completed=state.completed, pending=[p.tag for p in state.pending])

    def close(self) -> None:
        """Close the session log, then run ``on_close`` (each once)."""
        if self.log is not None:
            self.log.close()
        while self.on_close:
            self.on_close.pop()()

    def __enter__(self) -> MissionManager:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def request_stop(self) -> None:
        """Interrupt the running subtree at its next tick and drop the queue."""
        self._stop.set()

    def record_failure(self, command: str, exc: Exception) -> str:
        """A command that ended in an error instead of an outcome: the session goes on after it.

        What it still had queued is dropped (never run by the next command), the state is saved and the
        error goes to the session log and the observers as an ``error`` event, with the traceback when the
        failure is not an ``MmfError`` (a bug, in the framework or a plugin). Front ends call it and go on.

        Returns:
            The one line to show the operator.
        """
        import traceback

        if isinstance(exc, MmfError):
            text = shorten(str(exc), 1000)
            data: dict[str, Any] = {"command": command, "text": text}
        else:
            words = shorten(" ".join(str(exc).split()) or "no message")
            text = f"{type(exc).__name__}: {words} (an unexpected failure; its traceback is in the session log)"
            data = {"command": command, "text": text, "traceback": "".join(traceback.format_exception(exc))}
        self.pending.clear()
        # A disk or an observer that fails again must not hide the first failure, which the caller shows: each
        # recipient of the error gets it, in emit's order, whatever the one before it did.
        with contextlib.suppress(Exception):
            self.save_state()
        event = ManagerEvent("error", data)
        recipients = [
            self.log.write if self.log is not None else None,
            self.observe,
            self.on_event,
        ]
        for deliver in recipients:
            if deliver is not None:
                with contextlib.suppress(Exception):
                    deliver(event)
        return text

    # ------------------------------------------------------------------ the loop

    def handle(self, command: str) -> CommandOutcome:
        """Serve one operator command to the end (dialogue, execution, re-plans)."""
        outcome = CommandOutcome(command)
        self.emit("command", text=command)
        if command.strip().lower() in STOP_WORDS:
            self.request_stop()
            self.pending.clear()
            self.save_state()
            outcome.status = "stopped"
            self.emit("stop", text=command)
            return outcome
        self._stop.clear()
        accepted = self._plan_with_dialogue(command, outcome)
        if accepted is None:
            outcome.status = "rephrase"
            return outcome
        accepted = self._check_repeat(command, accepted, outcome)
        outcome.plan = accepted.tags
        outcome.confidence = accepted.cs
        skip = self.spec.manager.skip_tag
        tags = self._expand(accepted.tags)
        if not [t for t in tags if t != skip]:
            outcome.status = "skipped"
            self.emit("skip", command=command, plan=list(accepted.tags))
            return outcome
        if skip in tags:
            self.emit("skip", command=command, plan=list(accepted.tags))
        self.runtime.new_queue()
        for tag in tags:
            if tag == skip:
                continue
            if self.runtime.is_stop(tag):
                # A stop message runs no tree: it stops the guidance and ends the queue (thesis 6.2).
                self.runtime.stop(f"'{tag}' received")
                self.emit("stop", text=tag)
                if not self.pending:
                    outcome.status = "stopped"
                    self.save_state()
                    return outcome
                break
            self.pending.append(PendingTask(tag, command))
        self.save_state()
        outcome.status = self.run_pending(outcome)
        return outcome

    def run_pending(self, outcome: CommandOutcome | None = None) -> str:
        """Run the queued tasks; a failure re-plans with the failure context (no operator), within limits."""
        outcome = outcome if outcome is not None else CommandOutcome(self.pending[0].command if self.pending else "")
        while self.pending:
            task = self.pending[0]
            if task.tag in self.policy.confirm_tags and not self._confirm(task, outcome):
                self.pending.popleft()
                self.save_state()
                continue
            result = self._run(task)
            outcome.tasks.append(result)
            self.pending.popleft()
            if result.status == "SUCCESS":
                self._completed(task.tag)
            elif result.status == "ABORTED":
                self.pending.clear()
            # State first, log second: a kill between the two never leaves a logged result the state lacks.
            self.save_state()
            self.emit("task_result", **result.to_dict())
            if result.status == "SUCCESS":
                continue
            if result.status == "ABORTED":
                return "stopped"
            if result.status == "UNKNOWN" and not self._replan_unknown(task, result):
                self.pending.clear()
                self.save_state()
                return "unknown"
            if outcome.replans >= self.spec.manager.max_replans:
                self.pending.clear()
                self.save_state()
                self.emit("give_up", task=task.tag, replans=outcome.replans)
                return "failed"
            outcome.replans += 1
            self._replan_after_failure(task, result, outcome)
        return "done"

    # ------------------------------------------------------------------ steps

    def _replan_unknown(self, task: PendingTask, result: TaskResult) -> bool:
        """Ask before re-planning a task that may still run on the vehicle: a re-plan could run two missions."""
        question = Question(
            "unknown_outcome",
            f"'{task.tag}' may still run on the vehicle ({result.reason}). Re-plan anyway? "
            "(yes re-plans as after a failure; anything else drops the queue)",
            (task.tag,),
        )
        answer = self.operator.answer(question)
        replan = is_affirmative(answer)
        self.emit("unknown_outcome", question=question.text, answer=answer, tag=task.tag, replan=replan)
        return replan

    def _plan(self, request: PlanRequest, outcome: CommandOutcome) -> PlanOutcome:
        planned = self.planner.plan(self.memory, request, score=self.score)
        decision = decide(
            planned.tags,
            planned.unknown_tags,
            self.policy,
            oc=planned.oc,
            src=planned.src,
            similarity=planned.similarity,
        )
        planned = dataclasses.replace(planned, decision=decision)
        outcome.plans.append(planned)
        self.emit("plan", prompt_kind=request.kind, command=request.command, **planned.to_dict())
        return planned

    def _is_confident(self, planned: PlanOutcome) -> bool:
        return planned.decision is not None and planned.decision.action != "clarify"

    def _confirm(self, task: PendingTask, outcome: CommandOutcome) -> bool:
        """Ask before a confirm-always operation; a yes runs it, anything else drops it."""
        description = self.spec.operation(task.tag).description
        question = Question("confirm", f"About to run '{task.tag}' ({description}). Run it?", (task.tag,))
        answer = self.operator.answer(question)
        approved = is_affirmative(answer)
        if not approved:
            outcome.declined.append(task.tag)
        self.emit("confirm", question=question.text, answer=answer, tag=task.tag, run=approved)
        return approved

    def _plan_with_dialogue(self, command: str, outcome: CommandOutcome) -> PlanOutcome | None:
        request = PlanRequest(command)
        rounds = self.spec.manager.max_clarification_rounds
        previous: PlanOutcome | None = None
        confirmed = False
        for asked in range(rounds + 1):
            planned = self._plan(request, outcome)
            if confirmed and previous is not None:
                # The operator approved the plan shown to them: it runs whatever the re-plan scores. A re-plan
                # that differs would run something the operator never saw, so it is logged and dropped.
                if planned.tags != previous.tags:
                    self.emit(
                        "confirmed_plan_kept", plan=list(previous.tags), replanned=list(planned.tags), cs=planned.cs
                    )
                    return previous
                return planned
            if self._is_confident(planned):
                return planned
            if asked == rounds:
                break
            why = planned.decision.explain() if planned.decision is not None else "not decided"
            question = Question(
                "clarify",
                f"I would run: {planned.text or '(nothing)'} ({why}). Confirm, or tell me more.",
                planned.tags,
                planned.cs,
            )
            answer = self.operator.answer(question)
            outcome.clarifications += 1
            self.emit("clarify", question=question.text, answer=answer, plan=list(planned.tags), cs=planned.cs)
            confirmed = is_plain_confirmation(answer)
            previous = planned
            request = PlanRequest(
                command, kind="clarification", clarification=Clarification([t for t in planned.tags], answer)
            )
        question = Question("rephrase", "I am still not sure what you want. Please rephrase the request.")
        self.emit("rephrase", question=question.text)
        self.operator.answer(question)
        return None

    def _expand(self, tags: tuple[str, ...]) -> list[str]:
        # Only the world's own tags go to world.expand: a world may reject the manager's skip tag.
        skip = self.spec.manager.skip_tag
        return [e for t in tags for e in ([t] if t == skip else self.runtime.expand([t]))]

    def _repeat_candidates(self, tags: tuple[str, ...]) -> list[str]:
        if not self.spec.manager.repeat_check:
            return []
        watched = self.spec.manager.repeat_check_tags
        skip = self.spec.manager.skip_tag
        # An alias ("make move A") counts as completed when every mission it expands to is.
        return [
            t
            for t in tags
            if t != skip
            and (watched is None or t in watched)
            and (t in self.completed or all(e in self.completed for e in self.runtime.expand([t])))
        ]

    def _check_repeat(self, command: str, planned: PlanOutcome, outcome: CommandOutcome) -> PlanOutcome:
        repeated = self._repeat_candidates(planned.tags)
        if not repeated:
            return planned
        question = Question("repeat", f"'{', '.join(repeated)}' already completed. Repeat the mission?", planned.tags)
        answer = self.operator.answer(question)
        outcome.repeat_asked = True
        self.emit("repeat", question=question.text, answer=answer, plan=list(planned.tags))
        if is_affirmative(answer):
            return planned
        request = PlanRequest(command, kind="repeat", repeat=RepeatAnswer(list(planned.tags), answer))
        replanned = self._plan(request, outcome)
        if replanned.unknown_tags:
            return PlanOutcome(replanned.prompt, Plan((self.spec.manager.skip_tag,)))
        return replanned

    def _run(self, task: PendingTask) -> TaskResult:
        self.emit("task_start", tag=task.tag, command=task.command)
        ticks = 0

        def should_stop() -> bool:
            nonlocal ticks
            ticks += 1
            if self.on_tick is not None:
                self.on_tick()
            limit = self.stop_after_ticks
            return self._stop.is_set() or (limit is not None and ticks > limit)

        # The runtime adds the world's own stop requests and records a success in the memory.
        result = self.runtime.run_task(task.tag, task.params, should_stop=should_stop)
        self.stop_after_ticks = None
        return result

    def _completed(self, tag: str) -> None:
        # Every success, repeats included, for the repeat check; the memory's list is the runtime's.
        self.completed.append(tag)

    def _replan_after_failure(self, task: PendingTask, result: TaskResult, outcome: CommandOutcome) -> None:
        from mmframework.bt.task_events import events_as_sentences

        remaining = [p.tag for p in self.pending]
        failure = FailureContext(task.tag, events_as_sentences(result), remaining)
        self.emit("failure", task=task.tag, events=list(failure.events), remaining=remaining)
        planned = self._plan(PlanRequest(task.command, kind="failure", failure=failure), outcome)
        known = tuple(t for t in planned.tags if t not in planned.unknown_tags)
        skip = self.spec.manager.skip_tag
        tags = [t for t in self._expand(known) if t != skip and not self.runtime.is_stop(t)]
        self.pending = deque(PendingTask(t, task.command) for t in tags)
        self.emit("replan", task=task.tag, plan=list(planned.tags), attempt=outcome.replans)
        self.save_state()
