"""The scripted operators of the experiments: the TBM-1 task list and each operator's own phrasings.

``sessions/tbm1.yaml`` says what each task means for the Zeno missions; ``sessions/operator_N.yaml`` holds
one operator's commands for the three sets of thesis 6.6.1 and the words they use to confirm, correct and
decline. Both are package data, validated with pydantic and read with ``yaml.safe_load``.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib.resources import as_file, files
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from zeno_ros.yamlfiles import load_yaml_model

from .errors import ExperimentError, SessionsError

SetName = Literal["set1_training", "set2_test", "set3_order"]
SETS: tuple[SetName, ...] = ("set1_training", "set2_test", "set3_order")
SET_TITLES: dict[SetName, str] = {
    "set1_training": "Set 1: training commands, RAMI order",
    "set2_test": "Set 2: test commands, RAMI order",
    "set3_order": "Set 3: other test commands, a different order in each session",
}
RAMI_ORDER = ("reach_goal", "cross_gate", "map_buoys", "buoy_moves")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class TaskModel(_Strict):
    text: str = Field(description="The task as the rule book words it.")
    expect: list[str] = Field(min_length=1, description="The plan the SLM manager should produce first.")
    rule_based: list[list[str]] = Field(min_length=1, description="The `mmf send` commands for the task.")
    feasible: bool = Field(True, description="False: the vehicle cannot do it; left out of the success rate.")


class TaskListModel(_Strict):
    tasks: dict[str, TaskModel] = Field(min_length=1, description="Task id to its meaning.")
    plan_b: dict[str, list[str]] = Field(
        default_factory=dict, description="Failed mission to what a rule-based operator sends next."
    )


class StepModel(_Strict):
    task: str = Field(description="Task id of tbm1.yaml.")
    command: str = Field(min_length=1, description="What the operator types.")


class OperatorModel(_Strict):
    name: str = Field(description="Operator name.")
    style: str = Field("", description="How this operator words requests.")
    confirm: str = Field(description="The operator's confirmation of a proposed mission.")
    decline_repeat: str = Field(description="The operator's answer when asked to repeat a mission they did not mean.")
    corrections: dict[str, str] = Field(description="Task id to what the operator says when the mission is wrong.")
    sessions: dict[SetName, list[StepModel]] = Field(description="The operator's session in each set.")

    @model_validator(mode="after")
    def _every_set(self) -> OperatorModel:
        missing = [s for s in SETS if s not in self.sessions]
        if missing:
            msg = f"operator {self.name!r} has no session for {', '.join(missing)}"
            raise ValueError(msg)
        return self


@dataclass(frozen=True)
class Task:
    """One TBM-1 task.

    Attributes:
        id: its id in tbm1.yaml.
        text: the rule book's words.
        expect: the plan the SLM manager should produce first.
        rule_based: the `mmf send` commands a rule-based operator sends for it.
        feasible: whether the vehicle can do it at all.
    """

    id: str
    text: str
    expect: tuple[str, ...]
    rule_based: tuple[tuple[str, ...], ...]
    feasible: bool


@dataclass(frozen=True)
class Step:
    """One operator turn: the task and the operator's words for it."""

    task: Task
    command: str


@dataclass(frozen=True)
class Operator:
    """A scripted operator's phrasings (see ``sessions/operator_N.yaml``)."""

    name: str
    style: str
    confirm: str
    decline_repeat: str
    corrections: dict[str, str]
    sessions: dict[SetName, tuple[Step, ...]]


@dataclass(frozen=True)
class Session:
    """One session: an operator's steps in one set."""

    set_name: SetName
    operator: Operator
    steps: tuple[Step, ...]

    @property
    def name(self) -> str:
        """``set1_training/operator_1``."""
        return f"{self.set_name}/{self.operator.name}"


@dataclass(frozen=True)
class TaskList:
    """tbm1.yaml: the tasks and the rule-based operator's plan B."""

    tasks: dict[str, Task]
    plan_b: dict[str, tuple[str, ...]]


def sessions_dir() -> Path:
    """The bundled ``sessions/`` folder (package data)."""
    with as_file(files("zeno_ros") / "sessions") as path:
        return Path(path)


def load_tasks(path: Path | None = None) -> TaskList:
    """Read the task list (the bundled ``tbm1.yaml`` when None)."""
    path = path if path is not None else sessions_dir() / "tbm1.yaml"
    model = load_yaml_model(path, TaskListModel, SessionsError)
    tasks = {
        tid: Task(tid, t.text, tuple(t.expect), tuple(tuple(c) for c in t.rule_based), t.feasible)
        for tid, t in model.tasks.items()
    }
    return TaskList(tasks, {k: tuple(v) for k, v in model.plan_b.items()})


def load_operator(path: Path, tasks: TaskList) -> Operator:
    """Read one operator file; every step must name a task of ``tasks``.

    Raises:
        SessionsError: the file does not load, or a step names an unknown task.
    """
    model = load_yaml_model(path, OperatorModel, SessionsError)
    sessions: dict[SetName, tuple[Step, ...]] = {}
    for set_name, steps in model.sessions.items():
        built = []
        for i, step in enumerate(steps):
            task = tasks.tasks.get(step.task)
            if task is None:
                known = ", ".join(tasks.tasks)
                raise SessionsError(
                    f"unknown task {step.task!r} (known: {known})",
                    file=str(path),
                    field=f"sessions.{set_name}.{i}.task",
                )
            built.append(Step(task, step.command))
        sessions[set_name] = tuple(built)
    return Operator(model.name, model.style, model.confirm, model.decline_repeat, dict(model.corrections), sessions)


def load_operators(folder: Path | None = None, tasks: TaskList | None = None) -> list[Operator]:
    """Every ``operator_*.yaml`` of ``folder`` (the bundled one when None), in name order."""
    folder = folder if folder is not None else sessions_dir()
    tasks = tasks if tasks is not None else load_tasks(folder / "tbm1.yaml")
    paths = sorted(folder.glob("operator_*.yaml"), key=lambda p: (len(p.stem), p.stem))
    if not paths:
        raise SessionsError("no operator_*.yaml files", file=str(folder))
    return [load_operator(p, tasks) for p in paths]


def experiment_sessions(operators: list[Operator], per_set: int) -> list[Session]:
    """The first ``per_set`` operators' sessions of each set, set by set.

    Raises:
        ExperimentError: fewer operators than ``per_set``.
    """
    if per_set < 1 or per_set > len(operators):
        msg = f"sessions per set must be between 1 and {len(operators)} (one per scripted operator), got {per_set}"
        raise ExperimentError(msg)
    return [Session(s, op, op.sessions[s]) for s in SETS for op in operators[:per_set]]
