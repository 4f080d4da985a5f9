"""The manager's entry point: a prompt from the spec, the mission memory and the command."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from mmframework.memory import MissionMemory

from .inputs import PROMPT_KINDS, Clarification, FailureContext, PromptKind, RepeatAnswer
from .render import clarification_prompt, classic_prompt, failure_prompt, repeat_prompt

if TYPE_CHECKING:
    from mmframework.plugins import PluginHost
    from mmframework.spec.models import Operation, VehicleSpec


def available_operations(spec: VehicleSpec, host: PluginHost | None = None) -> list[str]:
    """The tags the planner may choose: the spec's operations, then the host's ``extra_operations``.

    A tag supplied twice (by the spec and a plugin) is listed once, where it first appears.
    """
    tags = list(spec.tags)
    if host is not None:
        for op in host.extra_operations(spec):
            if op.tag not in tags:
                tags.append(op.tag)
    return tags


def output_tags(spec: VehicleSpec, host: PluginHost) -> tuple[str, ...]:
    """Tags the planner may emit: the prompt's available operations (spec, then plugins' extras).

    Training gives them to the backend as the plans' vocabulary, and planning constrains decoding to them.
    """
    return tuple(available_operations(spec, host))


def prompt_context(
    spec: VehicleSpec,
    memory: MissionMemory | Mapping[str, Any],
    command: str,
    *,
    host: PluginHost | None = None,
    filtering: bool | None = None,
) -> list[str]:
    """The context sentences of ``command``: the host's ``render_memory_context`` hook when a plugin answers,
    else the keyword filter over the memory's rendered fields.

    Args:
        spec: the vehicle spec.
        memory: the mission memory, or a mapping of field to value (missing fields keep their defaults).
        command: the operator's request.
        host: the plugin host; None skips the hook.
        filtering: override of ``spec.keyword_filters.enabled`` (False puts every field in the context).
    """
    mission = memory if isinstance(memory, MissionMemory) else MissionMemory(spec, memory)
    if host is not None:
        sentences = host.render_memory_context(spec, mission, command)
        if sentences is not None:
            return list(sentences)
    return mission.context(command, filtering=filtering)


def render_prompt(
    spec: VehicleSpec,
    operations: Sequence[Operation | str],
    context_sentences: Sequence[str],
    command: str,
    *,
    kind: PromptKind = "classic",
    clarification: Clarification | None = None,
    failure: FailureContext | None = None,
    repeat: RepeatAnswer | None = None,
) -> str:
    """The prompt of ``kind`` from already computed operations and context (``build_prompt`` without the
    memory and the host; the dataset builder uses it with one snapshot of the operations).

    Raises:
        ValueError: the inputs do not match ``kind``.
    """
    _check_inputs(kind, clarification=clarification, failure=failure, repeat=repeat)
    if clarification is not None:
        return clarification_prompt(spec, operations, context_sentences, command, clarification)
    if failure is not None:
        return failure_prompt(spec, operations, context_sentences, command, failure)
    if repeat is not None:
        return repeat_prompt(spec, operations, context_sentences, command, repeat)
    return classic_prompt(spec, operations, context_sentences, command)


def build_prompt(
    spec: VehicleSpec,
    memory: MissionMemory | Mapping[str, Any],
    command: str,
    *,
    kind: PromptKind = "classic",
    clarification: Clarification | None = None,
    failure: FailureContext | None = None,
    repeat: RepeatAnswer | None = None,
    host: PluginHost | None = None,
    filtering: bool | None = None,
) -> str:
    """Build the prompt the planner sees, computing the context and the available operations.

    Args:
        spec: the vehicle spec.
        memory: the mission memory, or a mapping of field to value.
        command: the operator's request.
        kind: ``classic``, ``clarification``, ``failure`` or ``repeat``.
        clarification: required for (and only for) ``kind="clarification"``.
        failure: required for (and only for) ``kind="failure"``.
        repeat: required for (and only for) ``kind="repeat"``.
        host: the plugin host: its ``render_memory_context`` hook and ``extra_operations``.
        filtering: override of ``spec.keyword_filters.enabled``.

    Raises:
        ValueError: the inputs do not match ``kind``.
    """
    _check_inputs(kind, clarification=clarification, failure=failure, repeat=repeat)
    operations = available_operations(spec, host)
    context = prompt_context(spec, memory, command, host=host, filtering=filtering)
    return render_prompt(
        spec, operations, context, command, kind=kind, clarification=clarification, failure=failure, repeat=repeat
    )


def _check_inputs(kind: str, **inputs: object) -> None:
    if kind not in PROMPT_KINDS:
        msg = f"unknown prompt kind {kind!r} (known: {', '.join(PROMPT_KINDS)})"
        raise ValueError(msg)
    for name, value in inputs.items():
        if (value is not None) != (name == kind):
            need = "needs" if name == kind else "takes no"
            msg = f"a {kind!r} prompt {need} {name!r}"
            raise ValueError(msg)
