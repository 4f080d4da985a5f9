"""`mmf run VEHICLE`: the interactive chat or a scripted session over the vehicle's world."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from .app import app, echo, host
from .session import (
    ConfidenceOption,
    DecisionOption,
    LinkOption,
    ResumeOption,
    RosOption,
    ScenarioOption,
    SeedOption,
    SessionDirOption,
    SessionRequest,
    open_session,
)


@app.command("run")
def run_command(
    vehicle: Annotated[str, typer.Argument(help="Vehicle name or spec path.")],
    script: Annotated[Path | None, typer.Option(help="Scripted session YAML; without it, an interactive chat.")] = None,
    session_dir: SessionDirOption = None,
    resume: ResumeOption = False,
    scenario: ScenarioOption = None,
    confidence: ConfidenceOption = True,
    seed: SeedOption = 0,
    report: Annotated[Path | None, typer.Option(help="Where to write the session report JSON.")] = None,
    plot: Annotated[Path | None, typer.Option(help="Draw the mission map to this PNG (vehicles with a map).")] = None,
    realtime: Annotated[bool, typer.Option(help="Pace the simulation in wall-clock time.")] = False,
    decision: DecisionOption = None,
    ros: RosOption = False,
    link: LinkOption = None,
) -> None:
    """Run the mission manager: plan requests, ask when unsure, execute behavior trees, re-plan failures."""
    from mmframework.fileio import check_output

    # Output paths are checked before the model loads and the session starts (open_session checks the inputs).
    for output, what in ((report, "session report"), (plot, "map PNG")):
        if output is not None:
            check_output(output, what)
    h = host()
    request = SessionRequest(
        vehicle, script, session_dir, resume, scenario, confidence, seed, realtime, decision, ros, link
    )
    session = open_session(h, request)
    try:
        if session.script is None:
            from mmframework.manager.chat import run_chat

            run_chat(session.manager)
        else:
            session.play_script(report)
            echo(f"\nreport written to {report or session.paths.report}; session log {session.paths.log}")
    finally:
        session.close()
    if plot is not None:
        from .send import plot_world

        plot_world(h.vehicle_for(session.manager.spec), session.manager.executor.world, plot)
