"""Load-time checks of the templates a spec names, so a typo fails at `mmf validate`, not mid-mission.

Every template is compiled and rendered once in the sandbox with sample values: the memory sentences,
the dataset's constraints and correction texts, and the prompt-template overrides. A template that
only failed at `build-dataset` (or refused by the sandbox's limits) fails here. The errors name the field;
``catalogue.checks`` adds the spec's file and line (an override's own syntax error names its own file).
These checks need memory, templating and prompts, so they live above them, not in ``spec``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import jinja2

from mmframework.errors import SpecError

if TYPE_CHECKING:
    from mmframework.memory import MissionMemory
    from mmframework.spec.models import VehicleSpec

_SAMPLE_COMMAND = "go there"
_SAMPLE_KNOWLEDGE = "The gate is known."


def check_templates(spec: VehicleSpec) -> None:
    """Render every template of the spec once; raise a ``field: problem`` SpecError for the first failure."""
    from mmframework.memory import MissionMemory

    def fail(exc: SpecError, path: tuple[str, ...], hint: str | None = None) -> SpecError:
        return SpecError(exc.reason, file=exc.file, line=exc.line, field=".".join(path), hint=hint or exc.hint)

    memory = MissionMemory.defaults(spec)
    fields = [f.name for f in spec.memory]
    for i, field in enumerate(spec.memory):
        try:
            _check_names(field.render, {"value", *fields}, None)
            memory.sentence(field.name)
        except SpecError as exc:
            raise fail(exc, ("memory", str(i), "render"), "names available: value and every memory field") from None
    _check_constraints(spec, memory, fail)
    _check_corrections(spec, fail)
    _check_overrides(spec)


Fail = Callable[[SpecError, tuple[str, ...]], SpecError]


def _check_constraints(spec: VehicleSpec, memory: MissionMemory, fail: Fail) -> None:
    from mmframework.templating import environment

    values = {f.name: memory[f.name] for f in spec.memory}
    for i, expression in enumerate(spec.dataset.constraints):
        path = ("dataset", "constraints", str(i))
        try:
            check = environment().compile_expression(expression, undefined_to_none=False)
            # `done and typo` never reads `typo` while done is false: names are checked before evaluating.
            _check_names("{{ (" + expression + ") }}", set(values), "memory fields " + ", ".join(values))
            check(**values)
        except SpecError as exc:
            raise fail(exc, path) from None
        except jinja2.TemplateSyntaxError as exc:
            raise fail(SpecError(f"syntax error in the expression: {exc.message}"), path) from None
        except jinja2.UndefinedError as exc:
            raise fail(SpecError(f"{exc.message} (names available: memory fields)"), path) from None
        except jinja2.exceptions.SecurityError as exc:
            raise fail(SpecError(f"refused by the sandbox: {exc}"), path) from None
        except Exception as exc:  # noqa: BLE001 - a user expression can raise whatever Python raises
            raise fail(SpecError(f"fails on the default memory: {type(exc).__name__}: {exc}"), path) from None


def _check_names(source: str, available: set[str], described: str | None) -> None:
    """Raise UndefinedError-like SpecError for a name the template reads that is neither given nor global."""
    import jinja2.meta

    from mmframework.templating import environment

    env = environment()
    try:
        names = jinja2.meta.find_undeclared_variables(env.parse(source))
    except jinja2.TemplateSyntaxError:
        return  # rendering reports the syntax error with its own words
    unknown = sorted(names - available - set(env.globals))
    if unknown:
        names_note = f" (names available: {described})" if described else ""
        raise SpecError(f"template uses an undefined variable: {unknown[0]!r} is undefined{names_note}")


def _check_corrections(spec: VehicleSpec, fail: Fail) -> None:
    from mmframework.templating import render_string

    groups: tuple[tuple[str, list[str], dict[str, Any]], ...] = (
        ("context_corrections", spec.dataset.context_corrections, {"knowledge": _SAMPLE_KNOWLEDGE}),
        ("command_corrections", spec.dataset.command_corrections, {"command": _SAMPLE_COMMAND}),
    )
    for name, texts, values in groups:
        for i, text in enumerate(texts):
            path = ("dataset", name, str(i))
            try:
                _check_names(text, set(values), ", ".join(values))
                render_string(text, values, where=".".join(path))
            except SpecError as exc:
                raise fail(exc, path) from None


def _check_overrides(spec: VehicleSpec) -> None:
    overridden = [kind for kind, rel in spec.prompts.templates.model_dump().items() if rel is not None]
    for kind in overridden:
        field = ".".join(("prompts", "templates", kind))
        file = spec.prompts.templates.override(kind)
        if file is None or not file.is_file():
            raise SpecError(f"template file not found: {file}", field=field)
        try:
            jinja2.sandbox.SandboxedEnvironment().parse(file.read_text(encoding="utf-8"))
        except jinja2.TemplateSyntaxError as exc:
            raise SpecError(f"template syntax error: {exc.message}", file=str(file), line=exc.lineno) from None
        except (OSError, UnicodeDecodeError) as exc:
            raise SpecError(f"cannot read template: {exc}", field=field) from None
        # Rendering reports the template's file and the field; the prompt values are samples.
        _render_sample_prompt(spec, kind)


def _render_sample_prompt(spec: VehicleSpec, kind: str) -> None:
    from mmframework.prompts.inputs import Clarification, FailureContext, RepeatAnswer
    from mmframework.prompts.render import (
        clarification_prompt,
        classic_prompt,
        failure_prompt,
        paraphrase_prompt,
        repeat_prompt,
        self_reflection_prompt,
    )

    operations = list(spec.operations)
    plan = (operations[0].tag,)
    context = [_SAMPLE_KNOWLEDGE]
    if kind == "classic":
        classic_prompt(spec, operations, context, _SAMPLE_COMMAND)
    elif kind == "clarification":
        clarification_prompt(spec, operations, context, _SAMPLE_COMMAND, Clarification(plan, "confirmed"))
    elif kind == "failure":
        failure = FailureContext(plan[0], ("the task timed out",), ())
        failure_prompt(spec, operations, context, _SAMPLE_COMMAND, failure)
    elif kind == "repeat":
        repeat_prompt(spec, operations, context, _SAMPLE_COMMAND, RepeatAnswer(plan, "yes"))
    elif kind == "self_reflection":
        self_reflection_prompt("a prompt", plan, spec=spec)
    elif kind == "paraphrase":
        paraphrase_prompt(_SAMPLE_COMMAND, spec=spec)
