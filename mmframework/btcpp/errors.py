"""Errors of the BT.CPP export; an MmfError, so the CLI shows it as one line."""

from __future__ import annotations

from mmframework.errors import MmfError


class ExportError(MmfError):
    """A tree that BT.CPP v4 XML cannot carry faithfully: a name BT.CPP reserves, a value XML cannot hold."""
