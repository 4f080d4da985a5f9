"""The typer application and the options every command shares."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

if TYPE_CHECKING:
    from mmframework.plugins import PluginHost

app = typer.Typer(
    name="mmf",
    help="Natural-language mission management for underwater vehicles (planner model + behavior trees).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)


@dataclass
class GlobalOptions:
    """Options given before the command name."""

    plugins_dir: Path | None = None
    traceback: bool = False


OPTIONS = GlobalOptions()


@app.callback()
def _global(
    plugins_dir: Annotated[
        Path | None,
        typer.Option("--plugins-dir", envvar="MMF_PLUGINS_DIR", help="Folder of local plugins to load."),
    ] = None,
    traceback: Annotated[bool, typer.Option("--traceback", help="Show Python tracebacks (for developers).")] = False,
) -> None:
    OPTIONS.plugins_dir = plugins_dir
    OPTIONS.traceback = traceback


def host() -> PluginHost:
    """A fresh plugin host honouring --plugins-dir."""
    from mmframework.plugins import make_host

    return make_host(OPTIONS.plugins_dir)


def echo(text: str = "") -> None:
    """Print a line to stdout."""
    typer.echo(text)
