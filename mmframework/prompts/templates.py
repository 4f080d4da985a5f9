"""Where each prompt template comes from: a vehicle's override, else ``mmframework/templates/prompts/<kind>.j2``."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from mmframework.errors import SpecError
from mmframework.resources import templates_dir
from mmframework.templating import render_string

if TYPE_CHECKING:
    from mmframework.spec.models import VehicleSpec

TemplateKind = Literal["classic", "clarification", "failure", "repeat", "self_reflection", "paraphrase"]


@lru_cache(maxsize=16)
def default_template(kind: TemplateKind) -> Path:
    """The framework's template file of a prompt kind."""
    return templates_dir() / "prompts" / f"{kind}.j2"


def template_path(kind: TemplateKind, spec: VehicleSpec | None) -> Path:
    """The template file a vehicle uses for ``kind``: its override when it declares one."""
    override = spec.prompts.templates.override(kind) if spec is not None else None
    return override if override is not None else default_template(kind)


def render_prompt_template(kind: TemplateKind, spec: VehicleSpec | None, values: dict[str, Any]) -> str:
    """Render the template of ``kind`` with ``values``; problems name the template file."""
    override = spec.prompts.templates.override(kind) if spec is not None else None
    path = override if override is not None else default_template(kind)
    # The framework's own templates do not change while it runs; overrides are re-read when edited.
    source = _read(path) if override is not None else _read_cached(str(path), 0)
    try:
        return render_string(source, values, where=f"prompts.templates.{kind}")
    except SpecError as exc:
        raise SpecError(exc.reason, file=str(path), field=exc.field, hint=exc.hint) from None


def _read(path: Path) -> str:
    try:
        stamp = path.stat().st_mtime_ns
    except OSError as exc:
        raise SpecError(f"cannot read prompt template: {exc.strerror}", file=str(path)) from None
    return _read_cached(str(path), stamp)


# Keyed by modification time as well, so an edited override is picked up without a restart.
@lru_cache(maxsize=64)
def _read_cached(path: str, stamp: int) -> str:
    try:
        return Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise SpecError(f"cannot read prompt template: {exc.strerror}", file=path) from None
