"""`mmf run VEHICLE`: the interactive chat or a scripted session over the vehicle's world."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from mmframework.errors import MmfError

from .app import app, echo, host


def _default_session_dir(vehicle: str) -> Path:
    return Path("sessions") / vehicle


@app.command("run")
def run_command(
    vehicle: Annotated[str, typer.Argument(help="Vehicle name or spec path.")],
    script: Annotated[Path | None, typer.Option(help="Scripted session YAML; without it, an interactive chat.")] = None,
    session_dir: Annotated[
        Path | None, typer.Option(help="Session log and saved state (default sessions/VEHICLE).")
    ] = None,
    resume: Annotated[
        bool, typer.Option(help="Restore memory, completed tasks and the queue of the last run.")
    ] = False,
    scenario: Annotated[Path | None, typer.Option(help="World scenario file.")] = None,
    confidence: Annotated[bool, typer.Option(help="Score plans (OC, SRC, CS) and clarify low ones.")] = True,
    seed: Annotated[int, typer.Option(help="World and paraphrase seed.")] = 0,
    report: Annotated[Path | None, typer.Option(help="Where to write the session report JSON.")] = None,
    plot: Annotated[Path | None, typer.Option(help="Draw the mission map to this PNG (vehicles with a map).")] = None,
    realtime: Annotated[bool, typer.Option(help="Pace the simulation in wall-clock time.")] = False,
    decision: Annotated[
        str | None,
        typer.Option(
            help="Decision scheme instead of the spec's confidence.decision: 'thesis' or 'fitted' (`mmf calibrate`)."
        ),
    ] = None,
    ros: Annotated[bool, typer.Option("--ros", help="Run on the live vehicle through ROS_MASTER_URI.")] = False,
    link: Annotated[
        Path | None, typer.Option(help="With --ros: link file [default: ros_link.yaml by the spec].")
    ] = None,
) -> None:
    """Run the mission manager: plan requests, ask when unsure, execute behavior trees, re-plan failures."""
    from mmframework.fileio import check_input, check_output
    from mmframework.manager.script import load_script, run_script
    from mmframework.manager.session import SessionPaths, open_manager

    if decision not in (None, "thesis", "fitted"):
        raise MmfError(f"--decision: expected 'thesis' or 'fitted', got {decision!r}")
    # Inputs and output paths are checked before the model loads and the session starts.
    if scenario is not None:
        check_input(scenario, "scenario file")
    for output, what in ((report, "session report"), (plot, "map PNG")):
        if output is not None:
            check_output(output, what)
    h = host()
    loaded = load_script(script, vehicle=h.load_vehicle(vehicle).vehicle.name) if script is not None else None
    if loaded is not None and scenario is None and loaded.scenario is not None:
        scenario = (script.parent / loaded.scenario) if script is not None else None
        if scenario is not None:
            check_input(scenario, "scenario file (named by the script)")
    folder = session_dir or _default_session_dir(Path(vehicle).stem if vehicle.endswith(".yaml") else vehicle)
    runner = None
    if ros:
        from .live import open_link_executor

        runner = open_link_executor(h, vehicle, link)
    manager = open_manager(
        h,
        vehicle,
        session_dir=folder,
        scenario=scenario,
        seed=seed,
        resume=resume,
        score=confidence,
        realtime=realtime,
        decision_scheme="fitted" if decision == "fitted" else "thesis" if decision == "thesis" else None,
        runner=runner,
    )
    try:
        if loaded is None:
            from mmframework.manager.chat import run_chat

            run_chat(manager)
        else:
            result = run_script(manager, loaded)  # a resumed queue first, with the script's operator
            echo(result.render())
            from mmframework.fileio import write_text_atomic

            out = report or SessionPaths(folder).report
            write_text_atomic(out, json.dumps(result.to_dict(), indent=2, sort_keys=True) + "\n")
            echo(f"\nreport written to {out}; session log {SessionPaths(folder).log}")
    finally:
        manager.close()
        if runner is not None:
            runner.link.close()
    if plot is not None:
        from .logs import plot_world

        plot_world(h, manager.spec, manager.executor.world, plot)
