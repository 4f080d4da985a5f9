"""Errors of the behavior-tree layer; both are MmfErrors, so the CLI shows them as one line."""

from __future__ import annotations

from mmframework.errors import MmfError


class TreeBuildError(MmfError):
    """A subtree that cannot be built: an unknown behaviour, bad parameters, a missing subtree."""


class TaskError(MmfError):
    """A task that cannot run: no subtree for its tag, bad parameters, a behaviour that wrote bad memory."""
