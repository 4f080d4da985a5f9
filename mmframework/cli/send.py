"""The rule-based manager (thesis 6.4): `mmf send VEHICLE TAGS`.

`send` works for any vehicle: operations are the spec's plus those a plugin supplies at call time
(``extra_operations``, e.g. a missions file), and the world is whatever ``make_world`` returns. The optional
parts of a world that `send` uses are the protocols of ``mmframework.world``: aliases, stop messages, stop
requests, queue numbering, a configuration problem, ``RecordsBags`` (``--bag``), ``PacedRealtime``
(``--realtime``) and ``Plottable`` (``--plot``).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from mmframework.errors import MmfError

from .app import app, echo, host

if TYPE_CHECKING:
    from mmframework.bt.executor import TaskResult
    from mmframework.catalogue import Vehicle
    from mmframework.logs.mission_events import BagFormat
    from mmframework.world import World

_BAG_FORMATS = ("ros1", "ros2-mcap", "ros2-sqlite3")


def _bag_format(path: Path, given: str | None) -> BagFormat:
    if given is not None:
        if given not in _BAG_FORMATS:
            raise MmfError(f"unknown bag format {given!r} (known: {', '.join(_BAG_FORMATS)})")
        chosen: BagFormat = given  # type: ignore[assignment]
        return chosen
    suffix = path.suffix.lower()
    if suffix not in ("", ".bag", ".db3", ".mcap"):
        # Without this, x.txt would silently become a ROS 2 bag folder named x.txt/.
        msg = (
            f"--bag {path}: a bag is a .bag, .mcap or .db3 file, or a folder name without a suffix "
            f"(give --bag-format ros2-mcap to record a bag folder named {path.name})"
        )
        raise MmfError(msg)
    return "ros1" if suffix == ".bag" else "ros2-sqlite3" if suffix == ".db3" else "ros2-mcap"


@app.command("send")
def send_command(
    vehicle: Annotated[str, typer.Argument(help="Vehicle name or spec path.")],
    tags: Annotated[list[str], typer.Argument(help="Mission tags, in order; aliases expand to their missions.")],
    scenario: Annotated[Path | None, typer.Option(help="World scenario file (default: the plugin's).")] = None,
    bag: Annotated[Path | None, typer.Option(help="Record the run to this new bag (.mcap, .db3 or .bag).")] = None,
    bag_format: Annotated[
        str | None, typer.Option(help="ros1, ros2-mcap or ros2-sqlite3 [default: from the bag's suffix].")
    ] = None,
    plot: Annotated[Path | None, typer.Option(help="Draw the mission map to this PNG.")] = None,
    realtime: Annotated[bool, typer.Option(help="Pace the simulation to wall-clock time, for watching.")] = False,
    seed: Annotated[int, typer.Option(help="World seed (fault injection, noise).")] = 0,
    keep_going: Annotated[bool, typer.Option(help="Run the remaining missions after a failure.")] = False,
    verbose: Annotated[bool, typer.Option(help="Also print DEBUG lines and tree status changes.")] = False,
    ros: Annotated[bool, typer.Option("--ros", help="Send to the live vehicle through ROS_MASTER_URI.")] = False,
    link: Annotated[
        Path | None, typer.Option(help="With --ros: link file [default: ros_link.yaml by the spec].")
    ] = None,
) -> None:
    """Dispatch missions by name tag to the vehicle's behavior trees and print what each one did.

    Exits with code 1 when a mission did not succeed (after printing every mission's events).
    """
    from mmframework.fileio import check_input, check_output

    # Every path is checked before the world starts: a run of minutes must not fail at its last step.
    if scenario is not None:
        check_input(scenario, "scenario file")
    if plot is not None:
        check_output(plot, "map PNG")
    if bag is not None:
        check_output(bag, "bag")
        _bag_format(bag, bag_format)
    h = host()
    if ros:
        from .live import send_over_link

        sent, queued = send_over_link(h, vehicle, tags, link=link, keep_going=keep_going)
        _raise_unless_all_succeeded(sent, queued)
        return
    entry = h.vehicle(vehicle)
    spec = entry.spec
    world = entry.make_world(scenario, seed)
    if world is None:
        raise MmfError(no_world_message(spec.vehicle.name, h.spec_path(vehicle)))
    results, queued = dispatch_missions(
        entry,
        world,
        tags,
        bag=bag,
        bag_format=bag_format,
        plot=plot,
        realtime=realtime,
        keep_going=keep_going,
        verbose=verbose,
    )
    _raise_unless_all_succeeded(results, queued)


def no_world_message(name: str, spec_path: Path) -> str:
    """A vehicle without a world runs nothing in-process: say how to reach it live instead."""
    from mmframework.link.spec import LINK_FILE

    beside = spec_path.parent / LINK_FILE
    hint = (
        f"add --ros to send to the live vehicle through {beside.name} beside its spec"
        if beside.is_file()
        else "add --ros --link FILE to reach a live vehicle, or give its plugin a make_world hook"
    )
    return f"vehicle {name!r} has no world to run missions on in-process (no make_world for it); {hint}"


def _raise_unless_all_succeeded(results: list[TaskResult], queued: int) -> None:
    """``N of M missions did not succeed``: M counts the queue, so missions dropped after a failure count too."""
    failed = [f"{r.tag}: {r.status}" for r in results if not r.succeeded]
    if not failed:
        return
    ran = len(results)
    dropped = f"; {queued - ran} not run" if queued > ran else ""
    raise MissionFailedError(
        f"{len(failed)} of {queued} queued missions did not succeed ({'; '.join(failed)}){dropped}"
    )


class MissionFailedError(MmfError):
    """A dispatched mission failed or was aborted: `mmf send` exits with code 1."""


def dispatch_missions(
    vehicle: Vehicle,
    world: World,
    tags: list[str],
    *,
    bag: Path | None,
    bag_format: str | None,
    plot: Path | None,
    realtime: bool,
    keep_going: bool,
    verbose: bool,
) -> tuple[list[TaskResult], int]:
    """Run ``tags`` on ``world`` with the rule-based runtime, printing what happens; the bag and map around it.

    Returns the results of the missions that ran and the length of the queue the tags expanded to.
    """
    from mmframework.manager.mission_loop import SendTranscript, memory_lines, rule_based_runtime
    from mmframework.world import RecordsBags

    spec = vehicle.spec
    transcript = SendTranscript(echo, verbose=verbose)
    runtime = rule_based_runtime(vehicle, world, realtime=realtime)
    queue = runtime.queue_for(tags, transcript)
    if bag is not None:
        if not isinstance(world, RecordsBags):
            raise MmfError(f"vehicle {spec.vehicle.name!r}'s world cannot record bags")
        world.record(bag, _bag_format(bag, bag_format))
    try:
        results = runtime.run_queue(queue, transcript, keep_going=keep_going)
    finally:
        if bag is not None and isinstance(world, RecordsBags):
            # Kept even when a mission raised: the log of a run that went wrong is the one worth reading.
            written = world.close_recording()
            if written is not None:
                echo(f"bag written to {written}")
        if plot is not None:
            plot_world(vehicle, world, plot)
    for line in memory_lines(runtime.memory):
        echo(line)
    return results, len(queue)


def plot_world(vehicle: Vehicle, world: World, path: Path) -> None:
    """Draw the world's scene (the ``describe_scene`` hook, as the web console shows it) to ``path``.

    A world without a scene that is still ``Plottable`` draws itself.
    """
    from mmframework.world import Plottable

    scene = vehicle.describe_scene(world)
    try:
        if scene is not None:
            from mmframework.scene.plot import draw_scene

            draw_scene(scene, path)
        elif isinstance(world, Plottable):
            world.plot(path)
        else:
            echo(f"this vehicle's world has no map to plot; {path} not written")
            return
    except OSError as exc:
        raise MmfError(f"{path}: cannot write the map ({exc.strerror or exc})") from None
    echo(f"map written to {path}")
