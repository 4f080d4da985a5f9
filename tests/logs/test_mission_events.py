"""Mission events read from bags: their sentences, their JSON form, and the light modules' imports."""

from __future__ import annotations

import json
import subprocess
import sys

from mmframework.logs.mission_events import IngestResult, MissionEvent, MissionResult


def test_sentences_are_verbatim_apart_from_whitespace() -> None:
    event = MissionEvent(0, "INFO", "/n", "  Survey   operations\nare underway. ")
    assert event.to_sentence() == "Survey operations are underway."
    # No period is invented: the thesis keeps this line bare.
    assert MissionEvent(0, "ERROR", "/n", "Mission FAILED - target buoy NOT found").to_sentence().endswith("found")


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
        "import sys; import mmframework.logs, mmframework.logs.mission_events, mmframework.logs.errors, "
        "mmframework.logs.levels; "
        "print(sorted(m for m in sys.modules if m.split('.')[0] == 'rosbags'))"
    )
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout
    assert out.strip() == "[]"
