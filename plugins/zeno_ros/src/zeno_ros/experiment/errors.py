"""Errors of the experiment harness; all are ``MmfError``s, so the CLI prints them as one line."""

from __future__ import annotations

from mmframework.errors import MmfError, SpecError


class ExperimentError(MmfError):
    """The experiment cannot run (bad arguments, no model)."""


class SessionsError(SpecError):
    """A task list or operator file that does not load; reads like ``operator_1.yaml:7: sessions...: ...``."""
