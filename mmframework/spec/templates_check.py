"""Load-time checks of the templates a spec names, so a typo fails at `mmf validate`, not mid-mission."""

from __future__ import annotations

from pathlib import Path

import jinja2

from mmframework.errors import SpecError

from .models import VehicleSpec
from .positions import line_of


def check_templates(spec: VehicleSpec, spec_path: Path, lines: dict[tuple[str, ...], int]) -> None:
    """Render every memory sentence with the default memory and check template overrides exist and parse."""
    from mmframework.memory import MissionMemory

    where = str(spec_path)
    memory = MissionMemory.defaults(spec)
    for i, field in enumerate(spec.memory):
        path = ("memory", str(i), "render")
        try:
            memory.sentence(field.name)
        except SpecError as exc:
            raise SpecError(
                exc.reason,
                file=where,
                line=line_of(lines, path),
                field=".".join(path),
                hint="names available: value and every memory field",
            ) from None
    for kind, rel in spec.prompts.templates.model_dump().items():
        if rel is None:
            continue
        path = ("prompts", "templates", kind)
        file = spec_path.parent / rel
        if not file.is_file():
            raise SpecError(
                f"template file not found: {file}", file=where, line=line_of(lines, path), field=".".join(path)
            )
        try:
            jinja2.sandbox.SandboxedEnvironment().parse(file.read_text(encoding="utf-8"))
        except jinja2.TemplateSyntaxError as exc:
            raise SpecError(f"template syntax error: {exc.message}", file=str(file), line=exc.lineno) from None
