"""One function per prompt type: typed inputs in, the prompt text out (thesis eq. 4-7, 4.4 and 6.5).

Every function renders a jinja2 template (a vehicle's override from ``spec.prompts.templates``, else
``mmframework/templates/prompts/<kind>.j2``) in the sandboxed environment of ``mmframework.templating``. The
templates receive:

- ``labels``: the field labels of ``spec.prompts.labels`` (``labels.operations``, ``labels.task``...);
- ``operations``: the available tags, in order; ``context``: the context sentences joined into one
  line, or ``spec.prompts.empty_context`` when there are none; ``context_sentences``: the list itself;
- ``command`` and ``instruction``;
- ``previous_response`` (a plan string), ``clarification``, ``failure`` (``task``, ``events``,
  ``remaining``) and ``repeat`` in the prompts that have them;
- ``base_prompt`` and ``plan`` in the self-reflection prompt, ``command`` in the paraphrase prompt.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from mmframework.memory import join_context

from .inputs import Clarification, FailureContext, RepeatAnswer, plan_text
from .templates import render_prompt_template

if TYPE_CHECKING:
    from mmframework.spec.models import Operation, VehicleSpec


def _tags(operations: Sequence[Operation | str]) -> list[str]:
    return [op if isinstance(op, str) else op.tag for op in operations]


def _fields(
    spec: VehicleSpec,
    operations: Sequence[Operation | str],
    context_sentences: Sequence[str],
    command: str,
    instruction: str,
) -> dict[str, Any]:
    sentences = [s for s in context_sentences if s.strip()]
    return {
        "labels": spec.prompts.labels.model_dump(),
        "operations": _tags(operations),
        "context": join_context(sentences) if sentences else spec.prompts.empty_context,
        "context_sentences": sentences,
        "command": command,
        "instruction": instruction,
    }


def classic_prompt(
    spec: VehicleSpec, operations: Sequence[Operation | str], context_sentences: Sequence[str], command: str
) -> str:
    """The classic prompt (thesis eq. 4, 5.1.3): operations, context, command and instruction, one per line.

    Args:
        spec: the vehicle spec (labels, instruction, empty-context text, template override).
        operations: the available operations or their tags, in the order shown.
        context_sentences: the memory sentences selected for the command.
        command: the operator's request.

    Returns:
        The prompt text, without a trailing newline.
    """
    values = _fields(spec, operations, context_sentences, command, spec.prompts.instruction)
    return render_prompt_template("classic", spec, values)


def clarification_prompt(
    spec: VehicleSpec,
    operations: Sequence[Operation | str],
    context_sentences: Sequence[str],
    command: str,
    clarification: Clarification,
) -> str:
    """The clarification prompt (thesis eq. 5, 5.1.3): the classic fields, the uncertain previous response and
    the operator's clarification, with the clarification instruction.

    Args:
        spec: the vehicle spec.
        operations: the available operations or their tags.
        context_sentences: the memory sentences selected for the command.
        command: the command that produced the uncertain plan.
        clarification: the uncertain plan and the operator's answer.
    """
    values = _fields(spec, operations, context_sentences, command, spec.prompts.clarification_instruction)
    values["previous_response"] = plan_text(clarification.previous_response)
    values["clarification"] = clarification.text
    return render_prompt_template("clarification", spec, values)


def failure_prompt(
    spec: VehicleSpec,
    operations: Sequence[Operation | str],
    context_sentences: Sequence[str],
    command: str,
    failure: FailureContext,
) -> str:
    """The failure prompt (thesis eq. 6, 7 and 6.5): the classic fields plus the failure context.

    The failure context reads ``Failure context: Task 'find given pipeline' failed.``, then the events
    joined by `` | ``, then ``Remaining tasks were: check yellow pipe.`` (``none`` when the queue is
    empty); the words come from ``spec.prompts.labels`` (``failure``, ``task``, ``remaining``).

    Args:
        spec: the vehicle spec.
        operations: the available operations or their tags.
        context_sentences: the memory sentences selected for the command.
        command: the command whose plan failed.
        failure: the failed task, the mission events and the remaining tasks.
    """
    values = _fields(spec, operations, context_sentences, command, spec.prompts.instruction)
    values["failure"] = {"task": failure.task, "events": list(failure.events), "remaining": list(failure.remaining)}
    return render_prompt_template("failure", spec, values)


def repeat_prompt(
    spec: VehicleSpec,
    operations: Sequence[Operation | str],
    context_sentences: Sequence[str],
    command: str,
    repeat: RepeatAnswer,
) -> str:
    """The repeat-mission prompt (thesis 6.5): the classic fields, the plan that matched a completed task and
    the operator's answer to "repeat mission?".

    Args:
        spec: the vehicle spec.
        operations: the available operations or their tags.
        context_sentences: the memory sentences selected for the command.
        command: the operator's request.
        repeat: the repeated plan and the operator's answer.
    """
    values = _fields(spec, operations, context_sentences, command, spec.prompts.instruction)
    values["previous_response"] = plan_text(repeat.previous_response)
    values["repeat"] = repeat.text
    return render_prompt_template("repeat", spec, values)


def self_reflection_prompt(base_prompt: str, plan: Sequence[str] | str, *, spec: VehicleSpec | None = None) -> str:
    """The self-reflection prompt (thesis 4.4, eq. 14): ``base_prompt`` followed by the scoring question.

    The model answers ``1.0`` (correct), ``0.5`` (not sure) or ``0.0`` (incorrect).

    Args:
        base_prompt: a complete plan prompt, usually with a paraphrased command.
        plan: the plan being judged, as tags or as a plan string.
        spec: the vehicle spec, for its template override; None uses the framework's template.
    """
    return render_prompt_template("self_reflection", spec, {"base_prompt": base_prompt, "plan": plan_text(plan)})


def paraphrase_prompt(command: str, *, spec: VehicleSpec | None = None) -> str:
    """The prompt that asks an instruction-tuned model for a paraphrase of ``command`` (thesis eq. 9).

    Args:
        command: the operator's request.
        spec: the vehicle spec, for its template override; None uses the framework's template.
    """
    return render_prompt_template("paraphrase", spec, {"command": command})
