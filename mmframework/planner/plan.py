"""A plan: the task tags a planner answered, parsed once where the answer leaves the model."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from mmframework.planner.backend import TAG_SEPARATOR


@dataclass(frozen=True)
class Plan:
    """The tags of a plan, in order; two plans are the same plan when their tags are.

    Attributes:
        tags: The task tags, each trimmed, with runs of whitespace inside a tag collapsed.
    """

    tags: tuple[str, ...]

    @classmethod
    def parse(cls, text: str) -> Plan:
        """The plan a model's answer (or a dataset's target) spells: ``"a, b"`` -> tags ``a``, ``b``.

        The one rule for reading a plan string: split on commas, collapse whitespace, drop empty parts.
        """
        parts = (" ".join(part.split()) for part in text.split(TAG_SEPARATOR.strip()))
        return cls(tuple(part for part in parts if part))

    @property
    def text(self) -> str:
        """The plan as the model writes it: tags joined by ``", "``."""
        return TAG_SEPARATOR.join(self.tags)

    def unknown(self, known: Iterable[str]) -> tuple[str, ...]:
        """Tags no declared operation has (they are never executed)."""
        declared = set(known)
        return tuple(t for t in self.tags if t not in declared)

    def label(self) -> str:
        """The plan as the thesis prints it: ``Plan: 1. find yellow buoy 2. pass through``."""
        return "Plan: " + " ".join(f"{i}. {tag}" for i, tag in enumerate(self.tags, start=1))

    def __str__(self) -> str:
        return self.text


__all__ = ["Plan"]
