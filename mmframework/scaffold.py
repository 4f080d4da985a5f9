"""`mmf new-vehicle`: renders mmframework/templates/new_vehicle/ into a ready plugin package."""

from __future__ import annotations

import re
import shutil
import tempfile
from pathlib import Path

from mmframework.errors import MmfError
from mmframework.resources import templates_dir
from mmframework.templating import render_file

_NAME = re.compile(r"^[a-z][a-z0-9_]*$")
_PLACEHOLDER = "__name__"


SCHEMA_FILE = "vehicle.schema.json"
"""The spec's JSON schema, written at the plugin's root so that it moves with the plugin."""
SCHEMA_REF = f"../../{SCHEMA_FILE}"
"""``$schema`` of ``src/<name>/vehicle.yaml``: relative, so it works wherever the plugin lives."""


def scaffold_vehicle(name: str, parent: Path, *, force: bool = False) -> Path:
    """Create ``parent/name/`` from the scaffold templates and return it.

    The package is rendered in a temporary folder and moved into place at the end, so a failure leaves
    nothing behind.

    Raises:
        MmfError: a bad name, or an existing folder without ``force``.
    """
    if not _NAME.match(name):
        msg = f"vehicle name {name!r} must be lowercase letters, digits and _, starting with a letter"
        raise MmfError(msg)
    target = parent / name
    if target.exists() and not force:
        raise MmfError(f"{target} already exists (use --force to overwrite)")
    source = templates_dir() / "new_vehicle"
    from mmframework.spec.schema import schema_text

    values = {"name": name, "parent": str(parent), "schema_url": SCHEMA_REF, "schema_file": SCHEMA_FILE}
    parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(dir=parent, prefix=f".{name}."))
    try:
        for template in sorted(source.rglob("*.j2")):
            relative = template.relative_to(source).with_suffix("")
            out = staging / str(relative).replace(_PLACEHOLDER, name)
            out.parent.mkdir(parents=True, exist_ok=True)
            out.write_text(render_file(template, values) + "\n", encoding="utf-8")
        (staging / SCHEMA_FILE).write_text(schema_text(), encoding="utf-8")
        if target.exists():
            shutil.rmtree(target)
        staging.rename(target)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return target
