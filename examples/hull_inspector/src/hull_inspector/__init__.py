"""mmframework vehicle plugin hull_inspector."""

from __future__ import annotations

# Re-exported so that `mmf --plugins-dir` can load the package directly as a plugin.
from .plugin import describe_scene, make_world, register_behaviours, register_vehicles

__all__ = ["describe_scene", "make_world", "register_behaviours", "register_vehicles"]
