"""`mmf new-vehicle`: renders mmframework/templates/new_vehicle/ into a ready plugin package."""

from __future__ import annotations

import importlib.util
import keyword
import re
import sys
from collections.abc import Collection
from pathlib import Path

from mmframework.errors import MmfError, quote
from mmframework.fileio import write_owned_folder
from mmframework.resources import templates_dir
from mmframework.templating import render_file

_NAME = re.compile(r"^[a-z][a-z0-9_]*$")
_PLACEHOLDER = "__name__"
OWNER = "new-vehicle"
MAX_NAME = 64


SCHEMA_FILE = "vehicle.schema.json"
"""The spec's JSON schema, written at the plugin's root so that it moves with the plugin."""
SCHEMA_REF = f"../../{SCHEMA_FILE}"
"""``$schema`` of ``src/<name>/vehicle.yaml``: relative, so it works wherever the plugin lives."""


def name_problem(name: str, taken: Collection[str] = ()) -> str | None:
    """Why ``name`` cannot name a new vehicle package, or None.

    The name becomes a Python package, an entry point and a folder: it must be an identifier that is no
    keyword, short enough for any file system, and must not shadow an installed module or a loaded vehicle
    or plugin (``import os`` in the new plugin would find the plugin).
    """
    if len(name) > MAX_NAME:
        return f"vehicle name {quote(name)} is {len(name)} characters long (at most {MAX_NAME})"
    if not _NAME.match(name):
        return f"vehicle name {quote(name)} must be lowercase letters, digits and _, starting with a letter"
    if keyword.iskeyword(name) or keyword.issoftkeyword(name):
        return f"vehicle name {name!r} is a Python keyword: the plugin package could not be imported"
    if name in taken:
        return f"vehicle name {name!r} is taken by a loaded vehicle or plugin"
    if name in sys.stdlib_module_names or name in sys.builtin_module_names or _importable(name):
        return f"vehicle name {name!r} shadows the installed Python module {name!r}: choose another"
    return None


def _importable(name: str) -> bool:
    try:
        found = importlib.util.find_spec(name)
    except (ImportError, ValueError):
        return True  # something by that name is on the path and fails to load: still a clash
    # A bare folder on the path (a namespace package, such as an earlier scaffold in the current folder) is none.
    return found is not None and found.origin is not None


EDITS_HINT = "keep your edits elsewhere, or pass --force-overwrite-edits to replace them"


def scaffold_vehicle(
    name: str,
    parent: Path,
    *,
    force: bool = False,
    taken: Collection[str] = (),
    overwrite_edits: bool = False,
    ros_link: bool = False,
) -> Path:
    """Create ``parent/name/`` from the scaffold templates and return it.

    ``ros_link``: a YAML-only vehicle reached over ROS (``templates/new_vehicle_ros_link``): the spec, a link
    file, a tags table, ``msg/`` and a ``pyproject.toml`` whose ``mmframework.vehicles`` entry point names the
    package that holds them as data; no Python module. Otherwise a Python plugin with a behaviour leaf.

    The package is rendered in a temporary folder and moved into place at the end, so a failure leaves
    nothing behind. ``force`` replaces only a folder that new-vehicle wrote, that holds no other file and
    whose files are as it wrote them (its ``.mmf-manifest.json`` lists them with their SHA-256);
    ``overwrite_edits`` also replaces the files the user changed since. Anything else is refused, never deleted.

    Raises:
        MmfError: a bad name (see ``name_problem``), or an existing folder without ``force`` or not
            new-vehicle's own.
    """
    problem = name_problem(name, taken)
    if problem is not None:
        raise MmfError(problem)
    target = parent / name
    if target.exists() and not (force or overwrite_edits):
        raise MmfError(f"{target} already exists (use --force to overwrite a folder new-vehicle wrote)")
    source = templates_dir() / ("new_vehicle_ros_link" if ros_link else "new_vehicle")
    from mmframework.spec.schema import schema_text

    values = {"name": name, "parent": str(parent), "schema_url": SCHEMA_REF, "schema_file": SCHEMA_FILE}

    def write(staging: Path) -> None:
        for template in sorted(source.rglob("*.j2")):
            relative = template.relative_to(source).with_suffix("")
            out = staging / str(relative).replace(_PLACEHOLDER, name)
            out.parent.mkdir(parents=True, exist_ok=True)
            out.write_text(render_file(template, values) + "\n", encoding="utf-8")
        (staging / SCHEMA_FILE).write_text(schema_text(), encoding="utf-8")

    if parent.exists() and not parent.is_dir():
        raise MmfError(f"--dir {parent}: exists and is not a folder")
    write_owned_folder(target, OWNER, write, overwrite_edits=overwrite_edits, edits_hint=EDITS_HINT)
    return target
