"""mmframework vehicle plugin hull_inspector."""

from __future__ import annotations

# Re-exported so that `mmf --plugins-dir` can load the package directly as a plugin.
from .plugin import mmf_describe_scene, mmf_make_world, mmf_register_behaviours, mmf_register_vehicles

__all__ = ["mmf_describe_scene", "mmf_make_world", "mmf_register_behaviours", "mmf_register_vehicles"]
