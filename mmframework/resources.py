"""Where the framework's own templates live."""

from __future__ import annotations

from pathlib import Path


def templates_dir() -> Path:
    """The package's ``templates/`` folder (prompt templates and the scaffold), shipped in the wheel as package
    data, so an installed framework finds it as a checkout does."""
    return Path(__file__).resolve().parent / "templates"
