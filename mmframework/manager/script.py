"""Scripted sessions: commands plus the operator's answers, in a YAML file, and the report they produce."""

from __future__ import annotations

import statistics
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from mmframework.errors import SpecError
from mmframework.text import MAX_COMMAND, text_problem

from .operator import Question, ScriptedOperator

if TYPE_CHECKING:
    from .manager import CommandOutcome, MissionManager


class ScriptStep(BaseModel):
    """One operator turn."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    command: str = Field(description="What the operator types.")
    answers: list[str] = Field(default_factory=list, description="Answers to this command's questions, in order.")
    stop_after_ticks: int | None = Field(
        None, ge=0, description="The operator types 'stop' after this many ticks of the running task."
    )
    expect: list[str] | None = Field(None, description="The plan the operator means (for success accounting).")

    @field_validator("command")
    @classmethod
    def _command_is_text(cls, value: str) -> str:
        return _operator_text(value, "command", allow_empty=False)

    @field_validator("answers")
    @classmethod
    def _answers_are_text(cls, value: list[str]) -> list[str]:
        for answer in value:
            _operator_text(answer, "answer", allow_empty=True)
        return value

    @field_validator("expect")
    @classmethod
    def _tags_are_text(cls, value: list[str] | None) -> list[str] | None:
        for tag in value or []:
            _operator_text(tag, "tag", allow_empty=False)
        return value


def _operator_text(value: str, what: str, *, allow_empty: bool, limit: int | None = MAX_COMMAND) -> str:
    """What the operator says, checked as the console checks it (``mmframework.text``)."""
    problem = text_problem(value, limit=limit, allow_empty=allow_empty)
    if problem is not None:
        raise ValueError(f"the {what} {problem}")
    return value


class SessionScript(BaseModel):
    """A scripted session (`mmf run VEHICLE --script session.yaml`)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str = Field(description="Session name, shown in the report.")
    description: str = Field("", description="What the session exercises.")
    vehicle: str | None = Field(None, description="Vehicle the script is written for.")
    scenario: str | None = Field(None, description="World scenario file, relative to the script.")
    default_answer: str | None = Field(
        None, description="Answer to an unscripted question; null makes an unscripted question an error."
    )
    steps: list[ScriptStep] = Field(min_length=1, description="The operator's turns, in order.")

    @field_validator("name", "description", "vehicle", "scenario", "default_answer")
    @classmethod
    def _fields_are_text(cls, value: str | None) -> str | None:
        return None if value is None else _operator_text(value, "text", allow_empty=True, limit=None)


def load_script(path: Path, *, vehicle: str | None = None) -> SessionScript:
    """Read a session script; problems are one-line errors naming file and line.

    Args:
        path: The script.
        vehicle: The vehicle it is to run on; a script whose ``vehicle:`` names another is refused.
    """
    from mmframework.fileio import check_input
    from mmframework.spec.loader import clean_loc
    from mmframework.spec.positions import line_of
    from mmframework.spec.yaml_read import read_yaml

    check_input(path, "session script")  # read_yaml would block on a FIFO and read /dev/zero forever
    data, lines = read_yaml(path)
    try:
        script = SessionScript.model_validate(data)
    except ValidationError as exc:
        error = exc.errors(include_url=False)[0]
        loc = clean_loc(error["loc"])
        msg = error["msg"].removeprefix("Value error, ")
        raise SpecError(msg, file=str(path), line=line_of(lines, loc), field=".".join(loc) or None) from None
    if vehicle is not None and script.vehicle is not None and script.vehicle != vehicle:
        raise SpecError(
            f"the script is written for {script.vehicle!r}, not {vehicle!r}",
            file=str(path),
            line=line_of(lines, ("vehicle",)),
            field="vehicle",
            hint=f"run it on {script.vehicle}, or change its vehicle: field",
        )
    return script


class _FallbackOperator(ScriptedOperator):
    def __init__(self, default: str | None) -> None:
        super().__init__()
        self.default = default

    def answer(self, question: Question) -> str:
        if not self.unused and self.default is not None:
            self.asked.append(question)
            return self.default
        return super().answer(question)


@dataclass
class SessionReport:
    """What a session did, for people (``render``) and machines (``to_dict``)."""

    name: str
    outcomes: list[CommandOutcome] = field(default_factory=list)
    expected: list[list[str] | None] = field(default_factory=list)
    unused_answers: list[tuple[str, list[str]]] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        tasks = [t for o in self.outcomes for t in o.tasks]
        confidences = [o.confidence for o in self.outcomes if o.confidence is not None]
        matched = [m for m in self.plan_matches() if m is not None]
        return {
            "name": self.name,
            "commands_sent": len(self.outcomes),
            "tasks_run": len(tasks),
            "tasks_succeeded": sum(t.status == "SUCCESS" for t in tasks),
            "tasks_failed": sum(t.status == "FAILURE" for t in tasks),
            "tasks_aborted": sum(t.status == "ABORTED" for t in tasks),
            "task_success_rate": (sum(t.status == "SUCCESS" for t in tasks) / len(tasks)) if tasks else None,
            "commands_done": sum(o.status in {"done", "skipped"} for o in self.outcomes),
            "plans_as_expected": (sum(matched) / len(matched)) if matched else None,
            "mean_confidence": statistics.fmean(confidences) if confidences else None,
            "clarifications": sum(o.clarifications for o in self.outcomes),
            "repeat_questions": sum(o.repeat_asked for o in self.outcomes),
            "replans": sum(o.replans for o in self.outcomes),
            "skips": sum(o.status == "skipped" for o in self.outcomes),
            "unused_answers": [{"command": c, "answers": a} for c, a in self.unused_answers],
            "commands": [o.to_dict() for o in self.outcomes],
        }

    def plan_matches(self) -> list[bool | None]:
        """Per command: whether the final plan is the one the script says the operator meant (None: unsaid)."""
        return [None if e is None else o.plan == tuple(e) for o, e in zip(self.outcomes, self.expected, strict=True)]

    def render(self) -> str:
        data = self.to_dict()
        lines = [f"SESSION REPORT: {self.name}", ""]
        lines.append(f"{'#':>2}  {'command':<44} {'plan':<48} {'CS':>5}  {'status':<9} tasks")
        matches = self.plan_matches()
        for i, (o, expected, match) in enumerate(zip(self.outcomes, self.expected, matches, strict=True), 1):
            cs = f"{o.confidence:5.1f}" if o.confidence is not None else "    -"
            tasks = ", ".join(f"{t.tag}:{t.status}" for t in o.tasks) or "-"
            extra = []
            if o.clarifications:
                extra.append(f"clarified x{o.clarifications}")
            if o.repeat_asked:
                extra.append("repeat asked")
            if o.replans:
                extra.append(f"re-planned x{o.replans}")
            if expected is not None and not match:
                extra.append(f"meant: {', '.join(expected)}")
            note = f" [{'; '.join(extra)}]" if extra else ""
            lines.append(f"{i:>2}  {o.command[:44]:<44} {', '.join(o.plan)[:48]:<48} {cs}  {o.status:<9} {tasks}{note}")
        rate = data["task_success_rate"]
        mean = data["mean_confidence"]
        lines += [
            "",
            f"commands sent: {data['commands_sent']}   tasks run: {data['tasks_run']}   "
            f"succeeded: {data['tasks_succeeded']}   failed: {data['tasks_failed']}   "
            f"aborted: {data['tasks_aborted']}",
            f"task success rate: {rate:.1%}" if rate is not None else "task success rate: -",
            _plans_line(matches),
            f"mean confidence: {mean:.1f}" if mean is not None else "mean confidence: -",
            f"clarifications: {data['clarifications']}   repeat questions: {data['repeat_questions']}   "
            f"re-plans: {data['replans']}   skips: {data['skips']}",
        ]
        return "\n".join(lines)


def _plans_line(matches: list[bool | None]) -> str:
    """How many final plans were the ones the script says the operator meant."""
    said = [m for m in matches if m is not None]
    if not said:
        return "plans as meant: - (the script names no expected plans)"
    return f"plans as meant: {sum(said)}/{len(said)} ({sum(said) / len(said):.1%})"


def run_script(manager: MissionManager, script: SessionScript) -> SessionReport:
    """Finish the queue of a resumed session, then play every step of ``script`` through ``manager``."""
    operator = _FallbackOperator(script.default_answer)
    manager.operator = operator
    if manager.pending:
        # A resumed session finishes its queue first; a confirm-always task in it asks the script's operator.
        manager.run_pending()
    report = SessionReport(script.name)
    for step in script.steps:
        operator.push(step.answers)
        manager.stop_after_ticks = step.stop_after_ticks
        outcome = manager.handle(step.command)
        report.outcomes.append(outcome)
        report.expected.append(step.expect)
        # A confident plan asks nothing: scripted answers for it are noted, not an error.
        if operator.unused:
            report.unused_answers.append((step.command, operator.unused))
        operator.clear()
    return report
