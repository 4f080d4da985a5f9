"""Zeno's bag ingestion: the shared reader, with the mission status mapped to zeno's memory fields."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from mmframework.logs.mission_events import IngestResult

MEMORY_FIELDS = ("buoys_found", "completed_missions")


def zeno_memory_update(result: IngestResult) -> dict[str, object]:
    """``buoys_found`` (colours, first-found order) and ``completed_missions`` (SUCCESS tags, in order).

    Each mission status carries every buoy found so far, so the colours are the union of all of them. A
    mission counts as completed once one of its runs reported SUCCESS; a later failed or aborted run does
    not undo that (the thesis's "previous missions" lists what was done).
    """
    buoys: dict[str, None] = {}
    completed: dict[str, None] = {}
    for status in result.results:
        buoys.update(dict.fromkeys(c.strip().lower() for c in status.buoys_found if c.strip()))
        if status.status == "SUCCESS":
            completed[status.mission] = None
    return {"buoys_found": list(buoys), "completed_missions": list(completed)}


def ingest_zeno_bag(path: Path) -> IngestResult:
    """Read a ROS 1 or ROS 2 bag of a zeno mission.

    Raises:
        BagError: the bag cannot be read.
    """
    from mmframework.logs.reader import ingest_bag

    result = ingest_bag(path)
    return dataclasses.replace(result, memory_update=zeno_memory_update(result))
