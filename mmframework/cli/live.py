"""Live vehicles over a link: `mmf vehicle VEHICLE --ros` (the vehicle side) and the `--ros` paths of send and run."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from mmframework.errors import MmfError

from .app import app, echo, host

if TYPE_CHECKING:
    from mmframework.bt.executor import TaskResult
    from mmframework.link.executor import LinkExecutor
    from mmframework.link.ros1.watch import VehicleWatch
    from mmframework.link.spec import LinkSpec
    from mmframework.manager.manager import MissionManager
    from mmframework.manager.mission_loop import SendTranscript
    from mmframework.plugins import PluginHost
    from mmframework.spec.models import VehicleSpec
    from mmframework.web.live import LiveFeed


def load_vehicle_link(h: PluginHost, vehicle: str, link: Path | None) -> tuple[VehicleSpec, LinkSpec]:
    """The vehicle's spec and its link file (``ros_link.yaml`` beside the spec unless ``link`` names one)."""
    from mmframework.link.spec import link_path_for, load_link

    spec = h.load_vehicle(vehicle)
    return spec, load_link(link_path_for(h.spec_path(vehicle), link))


def open_link_executor(h: PluginHost, vehicle: str, link: Path | None) -> LinkExecutor:
    """A ``LinkExecutor`` over an opened ROS 1 link to the live vehicle (``ROS_MASTER_URI``).

    The link file's transport picks the link: topics (``ros1``) or an actionlib server (``ros1_action``). What
    opening did (a dead manager's node cleaned up) is printed to stderr as ``note:`` lines.
    """
    from mmframework.link.executor import LinkExecutor
    from mmframework.link.protocol import MissionLink
    from mmframework.link.spec import TopicLinkFile

    spec, link_spec = load_vehicle_link(h, vehicle, link)
    ros_link: MissionLink
    if isinstance(link_spec.file, TopicLinkFile):
        from mmframework.link.ros1.manager_link import Ros1MissionLink

        ros_link = Ros1MissionLink(link_spec)
    else:
        from mmframework.link.ros1.action_link import Ros1ActionLink

        ros_link = Ros1ActionLink(link_spec)
    ros_link.open()
    for note in ros_link.notes():
        typer.echo(f"note: {note}", err=True)
    return LinkExecutor(spec, link_spec, ros_link)


@app.command("vehicle")
def vehicle_command(
    vehicle: Annotated[str, typer.Argument(help="Vehicle name or spec path.")],
    ros: Annotated[
        bool, typer.Option("--ros", help="Serve over ROS 1 (ROS_MASTER_URI); the only transport today.")
    ] = False,
    link: Annotated[Path | None, typer.Option(help="Link file [default: ros_link.yaml beside the spec].")] = None,
    scenario: Annotated[Path | None, typer.Option(help="World scenario file.")] = None,
    seed: Annotated[int, typer.Option(help="World seed.")] = 0,
    speed: Annotated[
        float, typer.Option(help="Simulated seconds per wall second (1 real time, 0 as fast as possible).")
    ] = 1.0,
) -> None:
    """Run the vehicle side live: its world, perception, safe area and behavior trees as a ROS node.

    Missions start from the link's start messages (zeno: SIMM on /zeno/simm); statuses, objects, /rosout
    lines, odometry and RViz markers (/mmf/markers) are published until Ctrl-C.
    """
    if not ros:
        raise MmfError("mmf vehicle needs a transport: --ros (ROS 1 through ROS_MASTER_URI)")
    if speed < 0:
        raise MmfError(f"--speed must be 0 or more, got {speed}")
    from mmframework.bt.executor import Executor
    from mmframework.link.ros1.env import require_master, require_rospy
    from mmframework.link.ros1.vehicle_side import VehicleServer
    from mmframework.memory import MissionMemory

    h = host()
    spec, link_spec = load_vehicle_link(h, vehicle, link)
    entry = h.vehicle(vehicle)
    require_rospy()
    uri = require_master()
    world = entry.make_world(scenario, seed)
    if world is None:
        raise MmfError(f"vehicle {spec.vehicle.name!r} has no world to serve (no make_world for it)")
    run_spec = spec.model_copy(update={"operations": entry.operations()})
    executor = Executor(dataclasses.replace(entry, spec=run_spec), world=world, memory=MissionMemory(run_spec))
    server = VehicleServer(link_spec, world, executor, speed=speed, node_name=f"{spec.vehicle.name}_vehicle")
    topic = server.file.start.topic
    server.serve(
        ready=lambda: echo(
            f"vehicle {spec.vehicle.name} serving on {uri}: missions on {topic}",
        )
    )


def send_over_link(
    h: PluginHost, vehicle: str, tags: list[str], *, link: Path | None, keep_going: bool
) -> tuple[list[TaskResult], int]:
    """`mmf send --ros`: each tag as a start message to the live vehicle, its events printed as they ended.

    Returns the results of the missions that ran and the length of the queue the tags expanded to.
    """
    from mmframework.manager.mission_loop import MissionRuntime, memory_lines

    executor = open_link_executor(h, vehicle, link)
    runtime = MissionRuntime(
        executor, completed_field=executor.spec.manager.completed_field, known=list(executor.link_spec.table)
    )
    transcript = _link_transcript(executor)
    try:
        queue = runtime.queue_for(tags, transcript)
        results = runtime.run_queue(queue, transcript, keep_going=keep_going)
    finally:
        executor.link.close()
    for line in memory_lines(runtime.memory):
        echo(line)
    return results, len(queue)


def _link_transcript(executor: LinkExecutor) -> SendTranscript:
    """`mmf send`'s lines for a live vehicle: stamps from each mission's start, link notes, start latency."""
    from mmframework.link.executor import LINK_TOPIC
    from mmframework.manager.mission_loop import SendTranscript, event_line

    class LinkTranscript(SendTranscript):
        def stopped(self, tag: str, aborted: bool) -> None:
            self.say("  stop sent")

        def task_result(self, result: TaskResult) -> None:
            first = result.events[0].time_ns if result.events else 0
            for event in result.events:
                if event.topic == "/rosout" and event.level != "DEBUG":
                    # Vehicle stamps are ROS wall time: shown from the mission's first event.
                    self.say(f"  {event_line(dataclasses.replace(event, time_ns=event.time_ns - first))}")
            for event in result.events:
                if event.topic == LINK_TOPIC and event.level == "WARN":
                    self.say(f"  note: {event.text}")
            latency = (
                f", started {executor.latencies[-1] * 1000:.1f} ms after sending"
                if result.events and executor.latencies
                else ""
            )
            reason = f" ({result.reason})" if result.reason else ""
            self.say(f"  -> {result.status}{latency}{reason}")

    return LinkTranscript(echo)


def open_live_feed(manager: MissionManager, executor: LinkExecutor) -> tuple[LiveFeed, VehicleWatch]:
    """`mmf serve --ros`: the console's live feed, filled by a watch on the link's node (closed by the caller).

    The map comes from what the vehicle side publishes (odometry, mission objects, markers); silence on the
    heartbeat topic for the link's ``timeouts.link_lost_s`` is the manager's ``link_lost`` event.
    """
    import time

    from mmframework.link.ros1.env import master_uri
    from mmframework.link.ros1.watch import VehicleWatch
    from mmframework.web.live import LinkLiveness, LiveFeed, LiveScene

    spec = executor.link_spec.file
    name = manager.spec.vehicle.name
    if spec.heartbeat is None:
        raise MmfError(
            f"{executor.link_spec.path}: heartbeat: mmf serve --ros draws the vehicle and watches the link from its "
            "heartbeat topic; add a heartbeat section (docs/ros.md), or use mmf run --ros"
        )
    liveness = LinkLiveness(spec.heartbeat.topic, spec.timeouts.link_lost_s, manager.emit, time.monotonic())
    feed = LiveFeed(LiveScene(f"{name} live at {master_uri()}", name), liveness)
    watch = VehicleWatch(executor.link_spec, feed)
    watch.open()
    return feed, watch
