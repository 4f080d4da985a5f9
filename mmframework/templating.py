"""The one jinja2 environment: sandboxed, strict about undefined names, never autoescaped (plain text)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any

import jinja2
from jinja2.sandbox import SandboxedEnvironment

from mmframework.errors import SpecError


@lru_cache(maxsize=1)
def environment() -> SandboxedEnvironment:
    """A sandboxed environment for user-written templates (spec sentences, prompts, scaffold)."""
    env = SandboxedEnvironment(
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=False,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
    )
    return env


@lru_cache(maxsize=512)
def compile_template(source: str) -> jinja2.Template:
    """Compile a template string once; raises jinja2.TemplateSyntaxError."""
    return environment().from_string(source)


def render_string(source: str, values: dict[str, Any], *, where: str = "template") -> str:
    """Render ``source`` with ``values``; any jinja2 problem becomes a SpecError naming ``where``."""
    try:
        return compile_template(source).render(**values)
    except jinja2.UndefinedError as exc:
        raise SpecError(f"template uses an undefined variable: {exc.message}", field=where) from None
    except jinja2.TemplateSyntaxError as exc:
        raise SpecError(f"template syntax error: {exc.message}", field=where) from None
    except jinja2.exceptions.SecurityError as exc:
        raise SpecError(f"template refused by the sandbox: {exc}", field=where) from None


def render_file(path: Path, values: dict[str, Any]) -> str:
    """Render a template file with ``values``."""
    try:
        source = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise SpecError(f"cannot read template: {exc}", file=str(path)) from None
    try:
        return render_string(source, values, where="template")
    except SpecError as exc:
        raise SpecError(exc.reason, file=str(path), hint=exc.hint) from None
