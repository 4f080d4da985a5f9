"""Behavior-tree leaves of hull_inspector."""

from __future__ import annotations

from typing import Any

import py_trees


class HoldPosition(py_trees.behaviour.Behaviour):
    """Holds position for ``ticks`` ticks, then succeeds; replace with your vehicle's real action."""

    def __init__(self, name: str, context: Any = None, ticks: int = 2) -> None:
        super().__init__(name=name)
        self.context = context
        self.ticks = ticks
        self._left = ticks

    def initialise(self) -> None:
        self._left = self.ticks
        if self.context is not None:
            self.context.emit("INFO", "Holding position.")

    def update(self) -> py_trees.common.Status:
        self._left -= 1
        if self._left > 0:
            return py_trees.common.Status.RUNNING
        if self.context is not None:
            self.context.emit("INFO", "Position held.")
        return py_trees.common.Status.SUCCESS
