"""Errors of the link layer."""

from __future__ import annotations

from mmframework.errors import MmfError, SpecError


class LinkError(MmfError):
    """The link cannot be opened or used: no master, no transport, another manager already drives the vehicle."""


class LinkSpecError(SpecError):
    """A link file (``ros_link.yaml``) or its table that does not load or validate: file, line, field and a hint."""
