"""`mmf suggest-examples VEHICLE`: candidate training examples from an evaluation report or a session log."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from mmframework.errors import MmfError

from .app import app, echo, host


@app.command("suggest-examples")
def suggest_examples_command(
    vehicle: Annotated[str, typer.Argument(help="Registered vehicle name or spec file.")],
    from_report: Annotated[
        Path | None, typer.Option("--from-report", help="An `mmf evaluate --out` folder, or its report.json.")
    ] = None,
    from_session: Annotated[
        Path | None, typer.Option("--from-session", help="A session log (session.jsonl) or its session folder.")
    ] = None,
    out: Annotated[Path, typer.Option("--out", help="Where to write the candidates.")] = Path(
        "suggested-examples.yaml"
    ),
    top: Annotated[int, typer.Option("--top", min=1, help="Batches to suggest examples for, worst first.")] = 5,
    per_batch: Annotated[
        int, typer.Option("--per-batch", min=1, help="Most corrections and variations suggested per batch.")
    ] = 5,
    threshold: Annotated[
        float | None,
        typer.Option(
            "--threshold", min=0, max=100, help="Right plans below this CS count as unsure [default: the spec's]."
        ),
    ] = None,
) -> None:
    """Write candidate dataset examples for the batches with the most errors or the lowest confidence.

    The output is YAML in the spec's dataset form (plans entries with corrections, request variations) for a
    person to review; the spec itself is never written.
    """
    from mmframework import suggest

    if (from_report is None) == (from_session is None):
        raise MmfError("give exactly one of --from-report DIR and --from-session LOG")
    h = host()
    spec = h.load_vehicle(vehicle)
    limit = spec.confidence.threshold if threshold is None else threshold
    if from_report is not None:
        report = suggest.read_report(from_report)
        if report.get("vehicle") not in (None, spec.vehicle.name):
            raise MmfError(f"{from_report} is a report of {report['vehicle']!r}, not of {spec.vehicle.name!r}")
        observations = suggest.observations_from_report(report, spec, limit)
        source = str(from_report)
    else:
        assert from_session is not None
        observations = suggest.observations_from_session(suggest.read_session(from_session), limit)
        source = str(from_session)
    found = suggest.suggest_examples(spec, observations, source=source, threshold=limit, top=top)
    text = suggest.render_suggestions(spec, found, per_batch=per_batch)
    written = suggest.write_suggestions(text, out, h.spec_path(vehicle))
    wrong = sum(o.wrong for o in observations)
    echo(
        f"{len(observations)} observations ({wrong} wrong, {len(observations) - wrong} right but unsure); "
        f"suggestions for {len(found.findings)} batches"
        + (f" and {len(found.new_plans)} new plans" if found.new_plans else "")
    )
    for f in found.findings:
        cs = f.mean_cs
        echo(f"  {f.batch.id}: {len(f.errors)} wrong, {len(f.unsure)} unsure" + (f", mean CS {cs:.1f}" if cs else ""))
    echo(f"wrote {written}: review it, then copy what you keep into the spec's dataset section")
