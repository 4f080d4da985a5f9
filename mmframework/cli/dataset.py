"""The `mmf build-dataset` command."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from .app import app, echo, host

DEFAULT_OUT = Path("datasets")


@app.command("build-dataset")
def build_dataset_command(
    vehicle: Annotated[str, typer.Argument(help="A registered vehicle name or a spec YAML file.")],
    out: Annotated[
        Path | None,
        typer.Option(
            "--out",
            help="New, empty or earlier build-dataset folder [default: ./datasets/<vehicle>/].",
        ),
    ] = None,
    seed: Annotated[int | None, typer.Option("--seed", help="Random seed [default: the spec's dataset.seed].")] = None,
    filtering: Annotated[
        bool | None,
        typer.Option("--filter/--no-filter", help="Keyword filter on or off [default: the spec's keyword_filters]."),
    ] = None,
) -> None:
    """Build train.jsonl, val.jsonl, test.jsonl and stats.json from a vehicle's dataset section.

    The folder is written atomically: on any error nothing is written. A folder holding files that
    build-dataset did not write is refused, never emptied.
    """
    from mmframework.dataset import build_dataset, format_summary, write_dataset
    from mmframework.dataset.writer import OWNER
    from mmframework.errors import DatasetError
    from mmframework.fileio import owned_folder_problem

    entry = host().vehicle(vehicle)
    spec = entry.spec
    target = out if out is not None else DEFAULT_OUT / spec.vehicle.name
    problem = owned_folder_problem(target, OWNER)  # refused before the build, which can take a while
    if problem is not None:
        raise DatasetError(f"{target}: {problem}")
    dataset = build_dataset(entry, seed=seed, filtering=filtering)
    write_dataset(dataset, target)
    echo(format_summary(dataset.stats))
    echo()
    echo(f"wrote {target}/: train.jsonl, val.jsonl, test.jsonl, stats.json (sha256 {dataset.stats.sha256[:12]})")
