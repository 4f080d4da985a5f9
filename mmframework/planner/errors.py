"""Errors raised by the planner package."""

from __future__ import annotations

from mmframework.errors import MmfError


class ModelNotFoundError(MmfError):
    """Base weights of a planner backend are not available offline.

    The message is one readable line naming every place that was searched.
    """
