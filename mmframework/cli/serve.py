"""`mmf serve VEHICLE`: the mission manager with its operator console in the browser."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from .app import app, echo, host
from .runtime import _default_session_dir


@app.command("serve")
def serve_command(
    vehicle: Annotated[str, typer.Argument(help="Vehicle name or spec path.")],
    script: Annotated[
        Path | None, typer.Option(help="Play this session script first (its report is written), then serve.")
    ] = None,
    session_dir: Annotated[
        Path | None, typer.Option(help="Session log and saved state (default sessions/VEHICLE).")
    ] = None,
    resume: Annotated[
        bool, typer.Option(help="Restore memory, completed tasks and the queue of the last run.")
    ] = False,
    scenario: Annotated[Path | None, typer.Option(help="World scenario file.")] = None,
    confidence: Annotated[bool, typer.Option(help="Score plans (OC, SRC, CS) and clarify low ones.")] = True,
    seed: Annotated[int, typer.Option(help="World and paraphrase seed.")] = 0,
    realtime: Annotated[bool, typer.Option(help="Pace the simulation in wall-clock time (watch it move).")] = False,
    bind_host: Annotated[
        str,
        typer.Option("--host", help="Address to listen on. Any but loopback (127.0.0.1, ::1, localhost) exposes it."),
    ] = "127.0.0.1",
    port: Annotated[int, typer.Option(help="TCP port; 0 picks a free one.")] = 8765,
    access_log: Annotated[bool, typer.Option(help="Log every HTTP request.")] = False,
) -> None:
    """Run the mission manager and serve its console: chat, plans and confidence, questions, tasks, the map.

    Prints one URL with a random access token; open it in a browser. One browser holds control, others
    watch. A later ``--ros`` (as ``mmf run`` gets it) goes where the world is made, in ``open_manager``.
    """
    import json

    from mmframework.fileio import write_text_atomic
    from mmframework.manager.script import load_script, run_script
    from mmframework.manager.session import SessionPaths, open_manager
    from mmframework.manager.session_log import read_session_log
    from mmframework.web.server import check_port, is_loopback, open_console

    check_port(port)  # before the spec and the model load
    h = host()
    loaded = load_script(script, vehicle=h.load_vehicle(vehicle).vehicle.name) if script is not None else None
    if loaded is not None and scenario is None and loaded.scenario is not None and script is not None:
        scenario = script.parent / loaded.scenario
    folder = session_dir or _default_session_dir(Path(vehicle).stem if vehicle.endswith(".yaml") else vehicle)
    # The place for `--ros`: when `mmf run` gains its ROS mode, the same option and the same world it makes go
    # into this open_manager call; the console itself needs nothing else (it draws whatever world it is given).
    manager = open_manager(
        h, vehicle, session_dir=folder, scenario=scenario, seed=seed, resume=resume, score=confidence, realtime=realtime
    )
    paths = SessionPaths(folder)
    try:
        if loaded is not None:
            if manager.pending:
                manager.run_pending()
            result = run_script(manager, loaded)
            echo(result.render())
            write_text_atomic(paths.report, json.dumps(result.to_dict(), indent=2, sort_keys=True) + "\n")
        console = open_console(
            manager,
            h,
            read_session_log(paths.log) if paths.log.exists() else [],
            bind=bind_host,
            port=port,
            log=echo if access_log else None,
        )
        if not is_loopback(bind_host):
            echo(
                f"WARNING: the console listens on {bind_host}, not only on this machine. Anyone who can reach "
                "the port and has the URL's token controls the vehicle; the connection is not encrypted."
            )
        echo(f"mmf console for {manager.spec.vehicle.name}; open this URL (Ctrl-C stops):")
        echo(f"    {console.url}")
        console.run()
    finally:
        manager.close()
