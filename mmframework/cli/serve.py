"""`mmf serve VEHICLE`: the mission manager with its operator console in the browser."""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from mmframework.errors import MmfError

from .app import app, echo, host
from .runtime import _default_session_dir

if TYPE_CHECKING:
    from mmframework.manager.manager import MissionManager
    from mmframework.manager.planning import Planner
    from mmframework.plugins import PluginHost
    from mmframework.web.server import Console


@contextlib.contextmanager
def served_console(
    h: PluginHost,
    vehicle: str,
    *,
    session_dir: Path,
    ros: bool = False,
    link: Path | None = None,
    planner: Planner | None = None,
    before: Callable[[MissionManager], None] | None = None,
    bind: str = "127.0.0.1",
    port: int = 0,
    log: Callable[[str], None] | None = None,
    **manager_options: Any,
) -> Iterator[Console]:
    """A console over a new manager, in-process or over the live link (``ros``); everything closes on exit.

    Args:
        h: the plugin host.
        vehicle: vehicle name or spec path.
        session_dir: the session's folder.
        ros: run the tasks on the live vehicle through ``ROS_MASTER_URI`` and draw the map from what it
            publishes; otherwise on the plugin's world in this process.
        link: with ``ros``, the link file (default ``ros_link.yaml`` beside the spec).
        planner: default the vehicle's trained planner.
        before: called with the manager before the console opens (``--script``).
        bind: the address to listen on.
        port: the TCP port; 0 picks a free one.
        log: uvicorn's access lines; None keeps only warnings.
        manager_options: the rest of ``open_manager``'s options (scenario, seed, resume, score, realtime).
    """
    from mmframework.manager.session import SessionPaths, open_manager
    from mmframework.manager.session_log import read_session_log
    from mmframework.web.server import open_console

    runner = None
    watch = None
    with contextlib.ExitStack() as stack:
        if ros:
            from .live import open_link_executor, open_live_feed

            runner = open_link_executor(h, vehicle, link)
            stack.callback(runner.link.close)
        manager = open_manager(h, vehicle, session_dir=session_dir, planner=planner, runner=runner, **manager_options)
        stack.callback(manager.close)
        if before is not None:
            before(manager)
        feed = None
        if runner is not None:
            feed, watch = open_live_feed(manager, runner)
            stack.callback(watch.close)
            # First on exit: a link event after manager.close would write to a closed session log.
            stack.callback(feed.close)
        paths = SessionPaths(session_dir)
        history = read_session_log(paths.log) if paths.log.exists() else []
        yield open_console(manager, h, history, bind=bind, port=port, log=log, live=feed)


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
    ros: Annotated[
        bool,
        typer.Option("--ros", help="Run on the live vehicle through ROS_MASTER_URI; the map is what it publishes."),
    ] = False,
    link: Annotated[
        Path | None, typer.Option(help="With --ros: link file [default: ros_link.yaml by the spec].")
    ] = None,
    bind_host: Annotated[
        str,
        typer.Option("--host", help="Address to listen on. Any but loopback (127.0.0.1, ::1, localhost) exposes it."),
    ] = "127.0.0.1",
    port: Annotated[int, typer.Option(help="TCP port; 0 picks a free one.")] = 8765,
    access_log: Annotated[bool, typer.Option(help="Log every HTTP request.")] = False,
) -> None:
    """Run the mission manager and serve its console: chat, plans and confidence, questions, tasks, the map.

    Prints one URL with a random access token; open it in a browser. One browser holds control, others
    watch. With ``--ros`` the tasks run on the live vehicle (`mmf vehicle VEHICLE --ros`), the map is drawn
    from its odometry, mission objects and markers, and a silent link shows as "link lost".
    """
    import json

    from mmframework.fileio import write_text_atomic
    from mmframework.manager.script import load_script, run_script
    from mmframework.manager.session import SessionPaths
    from mmframework.web.server import check_port, is_loopback

    if ros and (scenario is not None or realtime):
        raise MmfError("--scenario and --realtime belong to the vehicle side with --ros: `mmf vehicle VEHICLE --ros`")
    check_port(port)  # before the spec and the model load
    h = host()
    loaded = load_script(script, vehicle=h.load_vehicle(vehicle).vehicle.name) if script is not None else None
    if loaded is not None and scenario is None and loaded.scenario is not None and script is not None and not ros:
        scenario = script.parent / loaded.scenario
    folder = session_dir or _default_session_dir(Path(vehicle).stem if vehicle.endswith(".yaml") else vehicle)

    def play(manager: MissionManager) -> None:
        if loaded is None:
            return
        if manager.pending:
            manager.run_pending()
        result = run_script(manager, loaded)
        echo(result.render())
        write_text_atomic(SessionPaths(folder).report, json.dumps(result.to_dict(), indent=2, sort_keys=True) + "\n")

    served = served_console(
        h,
        vehicle,
        session_dir=folder,
        ros=ros,
        link=link,
        before=play,
        bind=bind_host,
        port=port,
        log=echo if access_log else None,
        scenario=scenario,
        seed=seed,
        resume=resume,
        score=confidence,
        realtime=realtime,
    )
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
