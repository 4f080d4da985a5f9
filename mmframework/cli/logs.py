"""Mission logs and the vehicle's missions: `mmf ingest-bag`, `mmf missions` (`mmf send` is in send.py).

`missions` works for any vehicle: operations are the spec's plus those a plugin supplies at call
time (``extra_operations``, e.g. a missions file), and the world is whatever ``make_world`` returns. The
optional parts of a world that `send` uses are the protocols of ``mmframework.world``: aliases, stop
messages, stop requests, queue numbering, a configuration problem, ``RecordsBags`` (``--bag``),
``PacedRealtime`` (``--realtime``) and ``Plottable`` (``--plot``).
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from .app import app, echo, host

if TYPE_CHECKING:
    from mmframework.logs.mission_events import IngestResult


# --------------------------------------------------------------------------- ingest-bag


@app.command("ingest-bag")
def ingest_bag_command(
    path: Annotated[Path, typer.Argument(help="A ROS 1 .bag, a ROS 2 bag folder, or a .mcap / .db3 file.")],
    vehicle: Annotated[
        str | None, typer.Option(help="Vehicle whose plugin maps the bag to its memory (e.g. zeno_ros).")
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the raw ingest result as JSON.")] = False,
) -> None:
    """Read a ROS bag and tell its mission events, mission results and the memory update."""
    result = _ingest(path, vehicle)
    if as_json:
        echo(json.dumps(result.to_dict(), indent=2, sort_keys=True))
        return
    for line in describe_ingest(result):
        echo(line)


def _ingest(path: Path, vehicle: str | None) -> IngestResult:
    from mmframework.logs.reader import ingest_bag

    if vehicle is None:
        return ingest_bag(path)
    h = host()
    h.vehicles().get(vehicle)  # an unknown vehicle is an error, not a silent generic read
    result: IngestResult | None = h.ingest_logs(path, vehicle)
    if result is not None:
        return result
    # The generic reader knows buoys_found and completed_missions; a vehicle gets only the fields it has.
    generic = ingest_bag(path)
    fields = {f.name for f in h.load_vehicle(vehicle).memory}
    kept = {name: value for name, value in generic.memory_update.items() if name in fields}
    dropped = sorted(set(generic.memory_update) - fields)
    notes = generic.notes
    if dropped:
        notes = (*notes, f"{vehicle} has no memory field {', '.join(dropped)}: not part of its update")
    return dataclasses.replace(generic, memory_update=kept, notes=notes)


def describe_ingest(result: IngestResult) -> list[str]:
    """The ingest result in natural language, one line each."""
    from mmframework.bt.task_events import said
    from mmframework.manager.mission_loop import event_line

    kind = "ROS 1 bag" if result.format == "ros1" else f"ROS 2 bag ({result.format})"
    lines = [f"{result.path}: {kind}, {result.message_count} messages on {len(result.topics)} topics"]
    lines += [f"  note: {note}" for note in result.notes]
    lines.append("Mission events:" if result.events else "Mission events: none")
    lines += [f"  {event_line(event)}" for event in result.events]
    lines.append("Mission results:" if result.results else "Mission results: none")
    for r in result.results:
        reason = f": {r.reason}" if r.reason else ""
        lines.append(
            f"  Mission '{r.mission}' (id {r.mission_id}) {said(r.status)} at {r.time_ns / 1e9:.2f} s{reason}."
        )
    lines.append("Memory update:" if result.memory_update else "Memory update: none")
    for name, value in result.memory_update.items():
        shown = ", ".join(map(str, value)) if isinstance(value, list) else str(value)
        lines.append(f"  {name}: {shown or 'none'}")
    return lines


# --------------------------------------------------------------------------- missions


@app.command("missions")
def missions_command(
    vehicle: Annotated[str, typer.Argument(help="Vehicle name or spec path.")],
) -> None:
    """List the mission tags a vehicle accepts now (its missions file is read at every call)."""
    operations = host().vehicle(vehicle).operations()
    width = max(len(op.tag) for op in operations)
    for op in operations:
        runs = f" [{op.subtree}]" if op.subtree else ""
        echo(f"{op.tag:<{width}}  {op.description}{runs}")


# --------------------------------------------------------------------------- send
