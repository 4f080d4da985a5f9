"""Prompt and output text handling shared by backends; torch-free.

The encoder never sees the "Available operations" line: it is identical in every
prompt of a mission and the declared tags already define the output vocabulary and
the decoding constraint, so it only costs encoder time and dilutes attention. Lines
that are constant across the whole training set (e.g. the instruction) are dropped
for the same reason. The "Current knowledge" line is moved first so the context is
not truncated away and sits close to the start of the sequence.
"""

from __future__ import annotations

import re
from collections import Counter, defaultdict
from collections.abc import Iterable, Sequence

from mmframework.planner.backend import TrainExample

OPERATIONS_PREFIX = "available operations:"
CONTEXT_PREFIX = "current knowledge:"
COMMAND_PREFIX = "command:"


def constant_lines(prompts: Sequence[str], share: float = 0.99) -> frozenset[str]:
    """Lines present in at least ``share`` of ``prompts``.

    Args:
        prompts: Training prompts.
        share: Minimum fraction of prompts containing the exact line.

    Returns:
        The set of (stripped) constant lines; empty for fewer than 10 prompts.
    """
    if len(prompts) < 10:
        return frozenset()
    counts: Counter[str] = Counter()
    for prompt in prompts:
        counts.update({line.strip() for line in prompt.splitlines() if line.strip()})
    limit = share * len(prompts)
    return frozenset(line for line, n in counts.items() if n >= limit)


def _prefix(line: str) -> str:
    return line.split(":", 1)[0].strip().lower()


def droppable_lines(examples: Sequence[TrainExample], min_type_count: int = 20) -> frozenset[str]:
    """Lines the encoder can skip: constant overall, or constant within a prompt type.

    A type's constant lines (e.g. the fixed answer scale of self-reflection prompts)
    are dropped only if the type keeps a varying line whose field name no other
    type uses, so the prompt type stays recognisable.

    Args:
        examples: Training examples.
        min_type_count: Smallest type considered for type-constant lines.

    Returns:
        Exact stripped lines to remove before encoding.
    """
    drop = set(constant_lines([ex.prompt for ex in examples]))
    by_type: defaultdict[str, list[str]] = defaultdict(list)
    for ex in examples:
        by_type[ex.prompt_type].append(ex.prompt)
    prefixes = {
        kind: {_prefix(line) for p in prompts for line in p.splitlines() if line.strip()}
        for kind, prompts in by_type.items()
    }
    for kind, prompts in by_type.items():
        if len(prompts) < min_type_count:
            continue
        constant = constant_lines(prompts)
        varying = {
            _prefix(line) for p in prompts for line in p.splitlines() if line.strip() and line.strip() not in constant
        }
        others = set().union(*(v for k, v in prefixes.items() if k != kind))
        if varying - others:
            drop |= constant
    return frozenset(drop)


def encoder_text(prompt: str, drop: Iterable[str] = ()) -> str:
    """The part of ``prompt`` the encoder reads.

    Args:
        prompt: Full prompt.
        drop: Constant lines to remove (see ``constant_lines``).

    Returns:
        Lines without the operations line and ``drop``, context line first.
    """
    dropped = set(drop)
    context: list[str] = []
    rest: list[str] = []
    for raw in prompt.splitlines():
        line = raw.strip()
        if not line or line in dropped or line.lower().startswith(OPERATIONS_PREFIX):
            continue
        (context if line.lower().startswith(CONTEXT_PREFIX) else rest).append(line)
    return "\n".join(context + rest)


def command_span(text: str) -> tuple[int, int] | None:
    """Character span of the words after ``Command:`` in ``text``, or ``None``."""
    offset = 0
    for line in text.splitlines(keepends=True):
        stripped = line.strip()
        if stripped.lower().startswith(COMMAND_PREFIX):
            begin = offset + line.index(stripped)
            return begin + len(COMMAND_PREFIX), begin + len(stripped)
        offset += len(line)
    return None


def command_of(prompt: str) -> str:
    """The normalised ``Command:`` line of a prompt, or ``""``."""
    for raw in prompt.splitlines():
        line = raw.strip()
        if line.lower().startswith(COMMAND_PREFIX):
            return " ".join(line[len(COMMAND_PREFIX) :].lower().split())
    return ""


def context_dependent_batches(examples: Sequence[TrainExample], share: float = 0.2) -> set[str]:
    """Batches whose commands also occur with another target.

    Such batches can only be told apart by reading the context, so they are the
    ones to oversample.

    Args:
        examples: Training examples.
        share: Minimum fraction of a batch's examples with an ambiguous command.

    Returns:
        Batch ids judged context-dependent.
    """
    targets: defaultdict[str, set[str]] = defaultdict(set)
    for ex in examples:
        command = command_of(ex.prompt)
        if command:
            targets[command].add(ex.target)
    ambiguous: Counter[str] = Counter()
    sizes: Counter[str] = Counter()
    for ex in examples:
        sizes[ex.batch_id] += 1
        if len(targets.get(command_of(ex.prompt), ())) > 1:
            ambiguous[ex.batch_id] += 1
    return {b for b, n in sizes.items() if ambiguous[b] >= share * n}


_WORD = re.compile(r"[^\s,]+|,")


def output_words(text: str) -> list[str]:
    """Split an output into words and ``","`` separators (for token accuracy)."""
    return _WORD.findall(text)


def token_accuracy(generated: str, target: str) -> float:
    """Share of positions where generated and target words agree.

    Args:
        generated: Model output.
        target: Expected output.

    Returns:
        Matches divided by the longer length (1.0 when both are empty).
    """
    gen, tgt = output_words(generated), output_words(target)
    longest = max(len(gen), len(tgt))
    if longest == 0:
        return 1.0
    return sum(a == b for a, b in zip(gen, tgt, strict=False)) / longest
