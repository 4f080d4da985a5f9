"""The session `mmf run` and `mmf serve` share: options, inputs, the live link, the manager and the script."""

from __future__ import annotations

import contextlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from mmframework.errors import MmfError

if TYPE_CHECKING:
    from mmframework.link.executor import LinkExecutor
    from mmframework.link.ros1.watch import VehicleWatch
    from mmframework.manager.manager import MissionManager
    from mmframework.manager.script import SessionReport, SessionScript
    from mmframework.manager.session import SessionPaths
    from mmframework.planning import Planner
    from mmframework.plugins import PluginHost
    from mmframework.web.live import LiveFeed

# The options both commands take, declared once.
SessionDirOption = Annotated[
    Path | None, typer.Option("--session-dir", help="Session log and saved state (default sessions/VEHICLE).")
]
ResumeOption = Annotated[
    bool, typer.Option("--resume/--no-resume", help="Restore memory, completed tasks and the queue of the last run.")
]
ScenarioOption = Annotated[Path | None, typer.Option("--scenario", help="World scenario file.")]
ConfidenceOption = Annotated[
    bool, typer.Option("--confidence/--no-confidence", help="Score plans (OC, SRC, CS) and clarify low ones.")
]
SeedOption = Annotated[int, typer.Option("--seed", help="World and paraphrase seed.")]
DecisionOption = Annotated[
    str | None,
    typer.Option(
        "--decision",
        help="Decision scheme instead of the spec's confidence.decision: 'thesis' or 'fitted' (`mmf calibrate`).",
    ),
]
RosOption = Annotated[bool, typer.Option("--ros", help="Run on the live vehicle through ROS_MASTER_URI.")]
LinkOption = Annotated[
    Path | None, typer.Option("--link", help="With --ros: link file [default: ros_link.yaml by the spec].")
]


@dataclass(frozen=True)
class SessionRequest:
    """What the operator asked of a session on the command line."""

    vehicle: str
    script: Path | None = None
    session_dir: Path | None = None
    resume: bool = False
    scenario: Path | None = None
    confidence: bool = True
    seed: int = 0
    realtime: bool = False
    decision: str | None = None
    ros: bool = False
    link: Path | None = None


@dataclass
class CliSession:
    """An open session: its manager, the script to play (if any), its files and the live link (with ``--ros``).

    `mmf serve --ros` adds the console's live feed and the watch that fills it (``open_live_feed``).
    """

    manager: MissionManager
    script: SessionScript | None
    paths: SessionPaths
    runner: LinkExecutor | None = None
    feed: LiveFeed | None = None
    watch: VehicleWatch | None = None

    def play_script(self, report: Path | None = None) -> SessionReport | None:
        """Play the script (a resumed queue first, with the script's operator), print it and write its report."""
        from mmframework.fileio import write_text_atomic
        from mmframework.manager.script import run_script

        if self.script is None:
            return None
        result = run_script(self.manager, self.script)
        from .app import echo

        echo(result.render())
        write_text_atomic(report or self.paths.report, json.dumps(result.to_dict(), indent=2, sort_keys=True) + "\n")
        return result

    def open_live_feed(self) -> LiveFeed | None:
        """With ``--ros``: the console's live feed, filled by a watch on the link's node; None in-process."""
        if self.runner is None:
            return None
        from .live import open_live_feed

        self.feed, self.watch = open_live_feed(self.manager, self.runner)
        return self.feed

    def close(self) -> None:
        """Close the live feed, its watch, the manager (its log, its lock), then the link, in that order.

        The feed goes first: a link event after ``manager.close`` would write to a closed session log.
        """
        with contextlib.ExitStack() as stack:  # callbacks run last-in first-out, each even if one raised
            if self.runner is not None:
                stack.callback(self.runner.link.close)
            stack.callback(self.manager.close)
            if self.watch is not None:
                stack.callback(self.watch.close)
            if self.feed is not None:
                stack.callback(self.feed.close)


def default_session_dir(vehicle: str) -> Path:
    """``sessions/VEHICLE``, by the vehicle's name or its spec file's stem."""
    return Path("sessions") / (Path(vehicle).stem if vehicle.endswith(".yaml") else vehicle)


def open_session(h: PluginHost, request: SessionRequest, *, planner: Planner | None = None) -> CliSession:
    """Check the inputs, open the link (``--ros``) and the manager: the one assembly of `mmf run` and `mmf serve`.

    Inputs are checked before the model loads and the session starts, so a bad file fails in a moment.

    Args:
        h: the plugin host.
        request: what the command line asked for.
        planner: default the vehicle's trained planner (tests and benchmarks plan on a rule model).
    """
    from mmframework.fileio import check_input
    from mmframework.manager.script import load_script
    from mmframework.manager.session import SessionPaths, open_manager

    if request.decision not in (None, "thesis", "fitted"):
        raise MmfError(f"--decision: expected 'thesis' or 'fitted', got {request.decision!r}")
    scenario = request.scenario
    if scenario is not None:
        check_input(scenario, "scenario file")
    loaded = None
    if request.script is not None:
        loaded = load_script(request.script, vehicle=h.load_vehicle(request.vehicle).vehicle.name)
        # With --ros the world is the vehicle side's: the script's scenario is not this process's to load.
        if scenario is None and loaded.scenario is not None and not request.ros:
            scenario = request.script.parent / loaded.scenario
            check_input(scenario, "scenario file (named by the script)")
    folder = request.session_dir or default_session_dir(request.vehicle)
    runner = None
    if request.ros:
        from .live import open_link_executor

        runner = open_link_executor(h, request.vehicle, request.link)
    try:
        manager = open_manager(
            h,
            request.vehicle,
            session_dir=folder,
            scenario=scenario,
            seed=request.seed,
            resume=request.resume,
            score=request.confidence,
            realtime=request.realtime,
            decision_scheme="fitted" if request.decision == "fitted" else "thesis" if request.decision else None,
            runner=runner,
            planner=planner,
        )
    except BaseException:
        if runner is not None:
            runner.link.close()
        raise
    return CliSession(manager, loaded, SessionPaths(folder), runner)
