"""Bags written during missions and read back; the `mmf send`, `mmf missions` and `mmf ingest-bag` commands."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from zeno_ros.logs import ingest_zeno_bag

from mmframework.cli import main
from mmframework.plugins import PluginHost

from .conftest import WorldFactory


@pytest.mark.parametrize("name", ["run.mcap", "run.bag", "run.db3"])
def test_bag_written_during_missions_ingests_to_events_and_memory(
    make_world: WorldFactory, plugin_host: PluginHost, tmp_path: Path, name: str
) -> None:
    world, executor = make_world()
    bag = tmp_path / name
    fmt = {"mcap": "ros2-mcap", "bag": "ros1", "db3": "ros2-sqlite3"}[bag.suffix[1:]]
    world.record(bag, fmt)
    assert executor.run_task("go to NE goal").succeeded
    assert executor.run_task("make move black A").status == "FAILURE"
    assert world.close_recording() == bag
    ingested = plugin_host.ingest_logs(bag, "zeno_ros")
    assert ingested is not None and ingested.format == fmt
    lines = [e.text for e in ingested.events]
    assert lines[:3] == ["Mission 1 started.", "Mission reset initiated.", "Goal mission started."]
    assert "Mission FAILED - target buoy NOT found" in lines and lines[-1] == "The mission failed."
    assert {e.node for e in ingested.events} >= {"/bt_manager", "/guidance_manager"}
    assert [(r.mission, r.status) for r in ingested.results] == [
        ("go to NE goal", "RUNNING"),
        ("go to NE goal", "SUCCESS"),
        ("make move black A", "RUNNING"),
        ("make move black A", "FAILURE"),
    ]
    assert ingested.results[-1].reason == "Mission FAILED - target buoy NOT found"
    assert ingested.memory_update == {"buoys_found": [], "completed_missions": ["go to NE goal"]}
    assert ingested.topic_counts["/odom"] > 10


def test_bag_records_buoys_found_in_the_mission_status(make_world: WorldFactory, tmp_path: Path) -> None:
    world, executor = make_world()
    world.record(tmp_path / "map.mcap")
    assert executor.run_task("map buoy area B").succeeded
    world.close_recording()
    result = ingest_zeno_bag(tmp_path / "map.mcap")
    buoys = result.memory_update["buoys_found"]
    assert isinstance(buoys, list) and set(buoys) == {"black", "red", "white"}
    assert any(e.node == "/perception" and e.text.startswith("Buoy detected: red") for e in result.events)
    assert result.results[-1].buoys_found == tuple(world.objects.colors())


def test_other_vehicles_are_left_to_other_plugins(plugin_host: PluginHost, tmp_path: Path) -> None:
    assert plugin_host.ingest_logs(tmp_path / "x.mcap", "rami_poc") is None


def test_send_runs_missions_and_writes_bag_and_plot(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    code = main(["send", "zeno_ros", "go to received goal", "cross gate", "--bag", "out.mcap", "--plot", "map.png"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "== cross gate" in out and "Gate crossed successfully." in out and "-> SUCCESS" in out
    assert "memory completed_missions: go to received goal, cross gate" in out
    assert (tmp_path / "out.mcap").is_file()
    assert (tmp_path / "map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    code = main(["ingest-bag", "out.mcap", "--vehicle", "zeno_ros"])
    told = capsys.readouterr().out
    assert code == 0
    assert "ROS 2 bag (ros2-mcap)" in told and "INFO  /bt_manager: Mission 2 started." in told
    assert "Mission 'cross gate' (id 10) succeeded at" in told
    assert "completed_missions: go to received goal, cross gate" in told
    assert main(["ingest-bag", "out.mcap", "--json"]) == 0
    raw = json.loads(capsys.readouterr().out)
    assert raw["memory_update"]["completed_missions"] == ["go to received goal", "cross gate"]


def test_send_expands_aliases_and_stops_the_queue_on_failure(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    monkeypatch.chdir(tmp_path)
    code = main(["send", "zeno_ros", "make move A", "stop_mission", "go to NE goal"])
    captured = capsys.readouterr()
    assert code == 1
    assert "== make move black A" in captured.out
    assert "Remaining missions were: make move red A, make move white A, stop_mission, go to NE goal." in captured.out
    # The queue held five (the alias's three moves, the stop, the NE goal); four never ran (issue 40).
    assert captured.err.strip() == (
        "error: 1 of 5 queued missions did not succeed (make move black A: FAILURE); 4 not run"
    )
    code = main(["send", "zeno_ros", "map buoy area A", "stop_mission", "map buoy area B", "--keep-going"])
    out = capsys.readouterr().out
    assert code == 1 and "guidance stopped" in out and "All 3 buoys of the area were found." in out


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["send", "zeno_ros", "go to the moon"], "error: unknown mission 'go to the moon'"),
        (["send", "zeno_ros", "go to NE goal", "--bag", "x.txt", "--bag-format", "ros1"], "must end in .bag"),
        (["send", "zeno_ros", "go to NE goal", "--scenario", "nope.yaml"], "nope.yaml: scenario file not found"),
        (["ingest-bag", "missing.mcap"], "error: "),
        (["ingest-bag", "x.mcap", "--vehicle", "submarine"], "unknown vehicle 'submarine'"),
    ],
)
def test_cli_errors_are_one_line(
    args: list[str], message: str, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(args) == 1
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_missions_lists_tags_with_descriptions(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["missions", "zeno_ros"]) == 0
    out = capsys.readouterr().out
    assert "go to NW goal" in out and "Goal NW - Northwest subarea center [go_to_waypoint]" in out
    assert "make move A" in out and "runs make move black A, make move red A, make move white A" in out
