"""mmframework: natural-language mission management for underwater vehicles through behavior trees."""

from __future__ import annotations

import pluggy

__version__ = "0.1.0"

hookimpl = pluggy.HookimplMarker("mmframework")
"""Marker for plugin hook implementations: ``@mmframework.hookimpl``."""

__all__ = ["__version__", "hookimpl"]
