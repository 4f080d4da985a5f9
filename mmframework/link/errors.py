"""Errors of the link layer."""

from __future__ import annotations

from mmframework.errors import MmfError


class LinkError(MmfError):
    """The link cannot be opened or used: no master, no transport, another manager already drives the vehicle."""


class LinkSpecError(MmfError):
    """A link file (``ros_link.yaml``) that does not load or validate."""
