"""`mmf serve VEHICLE`: the mission manager with its operator console in the browser."""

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


@app.command("serve")
def serve_command(
    vehicle: Annotated[str, typer.Argument(help="Vehicle name or spec path.")],
    script: Annotated[
        Path | None, typer.Option(help="Play this session script first (its report is written), then serve.")
    ] = None,
    session_dir: SessionDirOption = None,
    resume: ResumeOption = False,
    scenario: ScenarioOption = None,
    confidence: ConfidenceOption = True,
    seed: SeedOption = 0,
    realtime: Annotated[bool, typer.Option(help="Pace the simulation in wall-clock time (watch it move).")] = False,
    decision: DecisionOption = None,
    ros: RosOption = False,
    link: LinkOption = None,
    bind_host: Annotated[
        str, typer.Option("--host", help="Address to listen on. Anything but 127.0.0.1 exposes the console.")
    ] = "127.0.0.1",
    port: Annotated[int, typer.Option(help="TCP port; 0 picks a free one.")] = 8765,
    access_log: Annotated[bool, typer.Option(help="Log every HTTP request.")] = False,
) -> None:
    """Run the mission manager and serve its console: chat, plans and confidence, questions, tasks, the map.

    Prints one URL with a random access token; open it in a browser. One browser holds control, others
    watch. The session is opened as `mmf run` opens it (`--ros` included); the console draws whatever world
    it is given.
    """
    from mmframework.manager.session_log import read_session_log
    from mmframework.web.server import LOOPBACK, open_console

    h = host()
    request = SessionRequest(
        vehicle, script, session_dir, resume, scenario, confidence, seed, realtime, decision, ros, link
    )
    session = open_session(h, request)
    paths = session.paths
    try:
        session.play_script()  # a resumed queue first, with the script's operator
        console = open_console(
            session.manager,
            h,
            read_session_log(paths.log) if paths.log.exists() else [],
            bind=bind_host,
            port=port,
            log=echo if access_log else None,
        )
        if bind_host != LOOPBACK:
            echo(
                f"WARNING: the console listens on {bind_host}, not only on this machine. Anyone who can reach "
                "the port and has the URL's token controls the vehicle; the connection is not encrypted."
            )
        echo(f"mmf console for {session.manager.spec.vehicle.name}; open this URL (Ctrl-C stops):")
        echo(f"    {console.url}")
        console.run()
    finally:
        session.close()
