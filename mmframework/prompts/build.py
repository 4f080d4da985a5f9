"""The manager's entry point: a prompt from the spec, the mission memory and the command."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from mmframework.memory import MissionMemory
from mmframework.spec.models import VehicleSpec

from .inputs import PROMPT_KINDS, Clarification, FailureContext, PromptKind, RepeatAnswer
from .render import clarification_prompt, classic_prompt, failure_prompt, repeat_prompt

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.spec.models import Operation


# prompts sits below the catalogue: a bare spec is taken as it is (a vehicle without plugin hooks), and a
# ``Vehicle`` is only read, never built here.


def available_operations(vehicle: Vehicle | VehicleSpec) -> list[str]:
    """The tags the planner may choose: the vehicle's operations (the spec's, then its plugin's), each once."""
    return list(output_tags(vehicle))


def output_tags(vehicle: Vehicle | VehicleSpec) -> tuple[str, ...]:
    """Tags the planner may emit: the prompt's available operations (spec, then plugins' extras).

    Training gives them to the backend as the plans' vocabulary, and planning constrains decoding to them.
    """
    return tuple(vehicle.tags) if isinstance(vehicle, VehicleSpec) else vehicle.tags()


def prompt_context(
    vehicle: Vehicle | VehicleSpec,
    memory: MissionMemory | Mapping[str, Any],
    command: str,
    *,
    filtering: bool | None = None,
) -> list[str]:
    """The context sentences of ``command``: the vehicle plugin's ``mmf_render_memory_context`` when it answers,
    else the keyword filter over the memory's rendered fields.

    Args:
        vehicle: the vehicle (a bare spec: no plugin hook).
        memory: the mission memory, or a mapping of field to value (missing fields keep their defaults).
        command: the operator's request.
        filtering: override of ``spec.keyword_filters.enabled`` (False puts every field in the context).
    """
    spec = vehicle if isinstance(vehicle, VehicleSpec) else vehicle.spec
    mission = memory if isinstance(memory, MissionMemory) else MissionMemory(spec, memory)
    if not isinstance(vehicle, VehicleSpec):
        sentences = vehicle.render_memory_context(mission, command)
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
    vehicle: Vehicle | VehicleSpec,
    memory: MissionMemory | Mapping[str, Any],
    command: str,
    *,
    kind: PromptKind = "classic",
    clarification: Clarification | None = None,
    failure: FailureContext | None = None,
    repeat: RepeatAnswer | None = None,
    filtering: bool | None = None,
) -> str:
    """Build the prompt the planner sees, computing the context and the available operations.

    Args:
        vehicle: the vehicle: its spec, operations and context hook (a bare spec: no plugin hook).
        memory: the mission memory, or a mapping of field to value.
        command: the operator's request.
        kind: ``classic``, ``clarification``, ``failure`` or ``repeat``.
        clarification: required for (and only for) ``kind="clarification"``.
        failure: required for (and only for) ``kind="failure"``.
        repeat: required for (and only for) ``kind="repeat"``.
        filtering: override of ``spec.keyword_filters.enabled``.

    Raises:
        ValueError: the inputs do not match ``kind``.
    """
    _check_inputs(kind, clarification=clarification, failure=failure, repeat=repeat)
    spec = vehicle if isinstance(vehicle, VehicleSpec) else vehicle.spec
    operations = available_operations(vehicle)
    context = prompt_context(vehicle, memory, command, filtering=filtering)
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
