"""Errors raised by the bag layer."""

from __future__ import annotations

from mmframework.errors import MmfError


class BagError(MmfError):
    """A bag could not be read or written; the message is one line naming the file."""
