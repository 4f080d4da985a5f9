"""`mmf serve VEHICLE`: the mission manager with its operator console in the browser."""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from mmframework.errors import MmfError

from .app import app, echo, host
from .session import (
    ConfidenceOption,
    DecisionOption,
    LinkOption,
    ResumeOption,
    ScenarioOption,
    SeedOption,
    SessionDirOption,
    SessionRequest,
    open_session,
)

if TYPE_CHECKING:
    from mmframework.planning import Planner
    from mmframework.plugins import PluginHost
    from mmframework.web.server import Console


@contextlib.contextmanager
def served_console(
    h: PluginHost,
    request: SessionRequest,
    *,
    planner: Planner | None = None,
    bind: str = "127.0.0.1",
    port: int = 0,
    log: Callable[[str], None] | None = None,
) -> Iterator[Console]:
    """The console over the session `mmf run` would open (``open_session``); everything closes on exit.

    The script (if any) plays first, a resumed queue with its operator; with ``--ros`` the live feed opens after
    it and the map is drawn from what the vehicle publishes. On exit the feed closes first, then its watch, the
    manager and the link.

    Args:
        h: the plugin host.
        request: the session the command line asked for.
        planner: default the vehicle's trained planner (tests and benchmarks plan on a rule model).
        bind: the address to listen on.
        port: the TCP port; 0 picks a free one.
        log: uvicorn's access lines; None keeps only warnings.
    """
    from mmframework.manager.session_log import read_session_log
    from mmframework.web.server import open_console

    session = open_session(h, request, planner=planner)
    try:
        session.play_script()
        feed = session.open_live_feed()
        paths = session.paths
        history = read_session_log(paths.log) if paths.log.exists() else []
        yield open_console(session.manager, h, history, bind=bind, port=port, log=log, live=feed)
    finally:
        session.close()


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
    ros: Annotated[
        bool,
        typer.Option("--ros", help="Run on the live vehicle through ROS_MASTER_URI; the map is what it publishes."),
    ] = False,
    link: LinkOption = None,
    bind_host: Annotated[
        str,
        typer.Option("--host", help="Address to listen on. Any but loopback (127.0.0.1, ::1, localhost) exposes it."),
    ] = "127.0.0.1",
    port: Annotated[int, typer.Option(help="TCP port; 0 picks a free one.")] = 8765,
    access_log: Annotated[bool, typer.Option(help="Log every HTTP request.")] = False,
) -> None:
    """Run the mission manager and serve its console: chat, plans and confidence, questions, tasks, the map.

    Prints one URL with a random access token; open it in a browser. One browser holds control, others
    watch. The session is opened as `mmf run` opens it. With ``--ros`` the tasks run on the live vehicle
    (`mmf vehicle VEHICLE --ros`), the map is drawn from its odometry, mission objects and markers, and a
    silent link shows as "link lost".
    """
    from mmframework.web.server import check_port, is_loopback

    if ros and (scenario is not None or realtime):
        raise MmfError("--scenario and --realtime belong to the vehicle side with --ros: `mmf vehicle VEHICLE --ros`")
    check_port(port)  # before the spec and the model load
    h = host()
    request = SessionRequest(
        vehicle, script, session_dir, resume, scenario, confidence, seed, realtime, decision, ros, link
    )
    served = served_console(h, request, bind=bind_host, port=port, log=echo if access_log else None)
    with served as console:
        if not is_loopback(bind_host):
            echo(
                f"WARNING: the console listens on {bind_host}, not only on this machine. Anyone who can reach "
                "the port and has the URL's token controls the vehicle; the connection is not encrypted."
            )
        if ros:
            from mmframework.link.ros1.env import master_uri

            echo(f"live vehicle at ROS_MASTER_URI={master_uri()}")
        echo(f"mmf console for {console.session.manager.spec.vehicle.name}; open this URL (Ctrl-C stops):")
        echo(f"    {console.url}")
        console.run()
