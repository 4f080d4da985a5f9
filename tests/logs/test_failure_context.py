"""Events become the natural-language failure context of the thesis (section 6.5)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from mmframework.logs.events import IngestResult, MissionEvent, MissionResult
from mmframework.logs.failure_context import build_failure_context, events_to_sentences, format_events

THESIS_LINES = [
    "Mission 1 started.",
    "Mission reset initiated.",
    "Move mission started.",
    "Checking mission memory for buoy information.",
    "Loaded 0 buoys from mission memory.",
    "Buoy position loaded from memory.",
    "Buoy not in memory - executing FindBuoy mission...",
    "Survey operations are underway.",
    "System is configuring parameters.",
    "Initiating survey operations.",
    "Guidance is ready.",
    "System and guidance are ready.",
    "Survey operations are underway.",
    "Survey was completed successfully.",
    "Mission FAILED - target buoy NOT found",
    "The mission failed.",
]

THESIS_CONTEXT = (
    "Failure context: Mission 'make move black A' failed.\n"
    "Mission 1 started. | Mission reset initiated. | Move mission started. | "
    "Checking mission memory for buoy information. | "
    "Loaded 0 buoys from mission memory. | Buoy position loaded from memory. | "
    "Buoy not in memory - executing FindBuoy mission... | "
    "Survey operations are underway. | System is configuring parameters. | "
    "Initiating survey operations. | Guidance is ready. | "
    "System and guidance are ready. | Survey operations are underway. | "
    "Survey was completed successfully. | "
    "Mission FAILED - target buoy NOT found | The mission failed.\n"
    "Remaining missions were: make move red A, make move white A."
)


def _events(lines: list[str]) -> list[MissionEvent]:
    return [MissionEvent(i, "ERROR" if "FAIL" in t else "INFO", "/manager", t) for i, t in enumerate(lines)]


def test_thesis_example_is_reproduced() -> None:
    context = build_failure_context(
        "make move black A", _events(THESIS_LINES), ["make move red A", "make move white A"]
    )
    assert context == THESIS_CONTEXT


def test_sentences_are_verbatim_apart_from_whitespace() -> None:
    event = MissionEvent(0, "INFO", "/n", "  Survey   operations\nare underway. ")
    assert event.to_sentence() == "Survey operations are underway."
    # No period is invented: the thesis keeps this line bare.
    assert MissionEvent(0, "ERROR", "/n", "Mission FAILED - target buoy NOT found").to_sentence().endswith("found")


def test_min_level_filters_and_blank_lines_are_dropped() -> None:
    events = [
        MissionEvent(0, "DEBUG", "/n", "tick"),
        MissionEvent(1, "INFO", "/n", "Mission 1 started."),
        MissionEvent(2, "INFO", "/n", "   "),
        MissionEvent(3, "WARN", "/n", "Low battery."),
        MissionEvent(4, "FATAL", "/n", "Thruster lost."),
    ]
    assert events_to_sentences(events) == ["Mission 1 started.", "Low battery.", "Thruster lost."]
    assert events_to_sentences(events, min_level="DEBUG")[0] == "tick"
    assert events_to_sentences(events, min_level="warning") == ["Low battery.", "Thruster lost."]
    assert format_events(events, sep=" / ", min_level="ERROR") == "Thruster lost."
    assert format_events([]) == ""
    with pytest.raises(ValueError, match="Unknown log level"):
        events_to_sentences(events, min_level="LOUD")


def test_empty_queue_reads_none() -> None:
    assert build_failure_context("m", []).endswith("Remaining missions were: none.")


def test_to_dict_is_json_serialisable() -> None:
    result = IngestResult(
        path="x.bag",
        format="ros1",
        events=(MissionEvent(5, "INFO", "/n", "hi", "/rosout_agg"),),
        results=(MissionResult("make move red A", "SUCCESS", 7, "", 2, ("red",)),),
        memory_update={"buoys_found": ["red"], "completed_missions": ["make move red A"]},
        topics={"/rosout": "rosgraph_msgs/msg/Log"},
        message_count=2,
    )
    data = json.loads(json.dumps(result.to_dict()))
    assert data["events"] == [{"time_ns": 5, "level": "INFO", "node": "/n", "text": "hi", "topic": "/rosout_agg"}]
    assert data["results"][0] == {
        "mission": "make move red A",
        "status": "SUCCESS",
        "time_ns": 7,
        "reason": "",
        "mission_id": 2,
        "buoys_found": ["red"],
    }
    assert data["format"] == "ros1"
    assert data["used_fallback_typestore"] is False
    assert data["memory_update"]["completed_missions"] == ["make move red A"]


def test_light_modules_do_not_import_rosbags() -> None:
    code = (
        "import sys; import mmframework.logs, mmframework.logs.events, mmframework.logs.errors, "
        "mmframework.logs.failure_context, mmframework.logs.levels; "
        "print(sorted(m for m in sys.modules if m.split('.')[0] == 'rosbags'))"
    )
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout
    assert out.strip() == "[]"
