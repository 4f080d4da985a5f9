"""Where the framework's own templates live."""

from __future__ import annotations

from pathlib import Path


def templates_dir() -> Path:
    """The top-level ``templates/`` folder of the checkout (the package is installed in editable mode)."""
    return Path(__file__).resolve().parent.parent / "templates"
