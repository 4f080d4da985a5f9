"""The checks of a loaded spec that need more than the spec: its templates rendered, its plugin names resolved.

``PluginHost`` runs them once per spec after ``spec.load_spec``; they sit above memory, templating, prompts
and the plugins they use, so the spec layer imports nothing above it. Each error names the spec's file, the
line of its field and the field, like the loader's own errors.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from mmframework.errors import SpecError
from mmframework.spec.loader import read_sources

from .plugin_checks import check_plugin_names
from .template_checks import check_templates

if TYPE_CHECKING:
    from mmframework.plugins import Registry

    from .vehicle import Vehicle


def check_vehicle(vehicle: Vehicle, vehicles: Registry, *, registered_as: str | None) -> None:
    """Raise one ``file:line: field: problem`` SpecError for the first template or plugin name that fails.

    Args:
        vehicle: the loaded vehicle (its spec, path, contributions and operations).
        vehicles: every registered vehicle, to refuse a spec that claims another plugin's vehicle name.
        registered_as: the vehicle name the spec was looked up by, or None when given as a file.
    """
    try:
        check_templates(vehicle.spec)
        check_plugin_names(vehicle, vehicles, registered_as=registered_as)
    except SpecError as exc:
        if exc.file is not None or vehicle.path is None:
            raise
        raise located(exc, vehicle.path) from None


def located(exc: SpecError, spec_path: Path) -> SpecError:
    """The same error with the spec's file and the line of its field (the YAML is read again, errors only)."""
    loc = tuple(exc.field.split(".")) if exc.field else ()
    where, line = read_sources(spec_path).locate(loc)
    return SpecError(exc.reason, file=where, line=line, field=exc.field, hint=exc.hint)
