"""The optional parts of a world the manager uses, found by duck typing (see `mmf send` for the same list).

A world may offer ``expand(tags)`` (aliases such as "make move A"), ``is_stop(tag)`` and ``stop(reason)``
(stop messages that run no tree), ``stop_requested()`` and ``new_queue()``. Worlds without them behave as if
tags never expand and nothing is a stop message.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any


class WorldHooks:
    """Calls a world's optional methods, with neutral defaults."""

    def __init__(self, world: Any) -> None:
        self.world = world

    def expand(self, tags: Sequence[str]) -> list[str]:
        expand = getattr(self.world, "expand", None)
        return list(expand(list(tags))) if callable(expand) else list(tags)

    def is_stop(self, tag: str) -> bool:
        is_stop = getattr(self.world, "is_stop", None)
        return bool(is_stop(tag)) if callable(is_stop) else False

    def stop(self, reason: str) -> None:
        stop = getattr(self.world, "stop", None)
        if callable(stop):
            stop(reason)

    def stop_requested(self) -> bool:
        requested = getattr(self.world, "stop_requested", None)
        return bool(requested()) if callable(requested) else False

    def new_queue(self) -> None:
        new_queue = getattr(self.world, "new_queue", None)
        if callable(new_queue):
            new_queue()
