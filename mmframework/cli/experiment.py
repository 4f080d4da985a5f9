"""`mmf experiment VEHICLE`: a vehicle plugin's experiment harness (the ``run_experiment`` hook)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from mmframework.errors import MmfError

from .app import app, echo, host


@app.command("experiment")
def experiment_command(
    vehicle: Annotated[str, typer.Argument(help="Registered vehicle name.")],
    out: Annotated[Path | None, typer.Option(help="Report folder (default reports/VEHICLE/experiment).")] = None,
    quick: Annotated[bool, typer.Option("--quick", help="A small model and one session per set (CI).")] = False,
    sessions: Annotated[
        int | None, typer.Option("--sessions", min=1, help="Sessions per set (default: the plugin's choice).")
    ] = None,
    adapter: Annotated[
        Path | None, typer.Option("--adapter", help="Model folder to run instead of the spec's cached model.")
    ] = None,
) -> None:
    """Run the vehicle's experiments (thesis 6.6.1) and write the report."""
    if quick and adapter is not None:
        raise MmfError("--quick trains its own small model; leave out --adapter or --quick")
    h = host()
    h.vehicles().get(vehicle)  # an unknown vehicle is an error naming the known ones
    folder = out or Path("reports") / vehicle / "experiment"
    from mmframework.fileio import hold_lock

    # Two experiments into one report folder would replace each other's session logs mid-run.
    with hold_lock(folder.parent / f".{folder.name}.lock", f"experiment folder {folder}"):
        report = h.run_experiment(vehicle, folder, quick, sessions, adapter)
    if report is None:
        raise MmfError(f"vehicle {vehicle!r} has no experiment harness (no plugin implements run_experiment for it)")
    echo(f"report written to {report}")
