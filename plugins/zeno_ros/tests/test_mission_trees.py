"""Every mission type driven through its real py_trees tree by the generic executor, to success and failure.

Success and failure follow thesis 6.2: goal reached; gate crossed; survey path finished; buoy found; the
last of the four points around the buoy reached; every buoy of the area found; stop aborts.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from zeno_ros.sim.geodesy import NE
from zeno_ros.sim.scenario import default_scenario_path

from mmframework.bt.task_events import is_status_change

from .conftest import WorldFactory, texts


def add_mission(path: Path, tag: str, kind: int, north: float, east: float, **fields: object) -> None:
    """Append a mission at local (north, east) of the bundled scenario to a missions file."""
    from zeno_ros.sim.scenario import load_scenario

    geo = load_scenario().frame.to_geo(NE(north, east))
    lines = [
        f'  "{tag}":',
        f"    mission_tag: {kind}",
        f"    latitude: {geo.latitude:.8f}",
        f"    longitude: {geo.longitude:.8f}",
    ]
    lines += [
        f"    {key}: {value!r}" if isinstance(value, str) else f"    {key}: {str(value).lower()}"
        for key, value in fields.items()
    ]
    path.write_text(path.read_text().replace("aliases:", "\n".join(lines) + "\naliases:"))


def test_go_to_waypoint_succeeds_at_goal_and_yaw(make_world: WorldFactory) -> None:
    world, executor = make_world()
    result = executor.run_task("go to received goal")
    assert result.succeeded, result.reason
    goal = world.to_local(world.missions.current.resolve("go to received goal"))
    assert world.sim.state.position.distance_to(goal) <= 0.3
    assert abs(world.sim.state.yaw - 3.14159 / 2) < 0.06  # yaw 90 with use_yaw
    assert texts(result)[:3] == ["Mission 1 started.", "Mission reset initiated.", "Goal mission started."]
    assert world.history[-1].status == "SUCCESS"


def test_goal_outside_safe_area_cancels_the_mission(make_world: WorldFactory, missions_path: Path) -> None:
    add_mission(missions_path, "go to far goal", 1, 40.0, 0.0, description="outside")
    world, executor = make_world()
    result = executor.run_task("go to far goal")
    assert result.status == "FAILURE"
    assert "outside the safe area" in result.reason and "mission cancelled" in result.reason
    assert result.failed_step == "go to goal"
    assert texts(result)[-2:] == [result.reason, "The mission failed."]
    assert world.sim.steps == 0  # the vehicle never moved
    assert world.history[-1].status == "FAILURE"


@pytest.mark.parametrize("tag", ["central survey", "SW quadrant survey"])
def test_survey_succeeds_when_the_path_is_finished(make_world: WorldFactory, tag: str) -> None:
    world, executor = make_world()
    result = executor.run_task(tag)
    assert result.succeeded, result.reason
    assert "Survey was completed successfully." in texts(result)
    assert not world.sim.busy


def test_survey_leaving_the_safe_area_is_cancelled(make_world: WorldFactory, missions_path: Path) -> None:
    missions_path.write_text(missions_path.read_text().replace("    radius: 6.0", "    radius: 30.0", 1))
    _, executor = make_world()
    result = executor.run_task("central survey")
    assert result.status == "FAILURE"
    assert result.reason.startswith("Survey path is outside the safe area")


def test_cross_gate_finds_both_yellow_buoys_and_passes_between(make_world: WorldFactory) -> None:
    world, executor = make_world()
    result = executor.run_task("cross gate")
    assert result.succeeded, result.reason
    assert len(world.objects.of_color("yellow")) == 2
    gate_north = world.scenario.gate[0].position.north
    crossing = [m for m in world.marks if m.kind == "gate"][-1].points
    # The two points lie 1 m either side of the gate line, between the buoys.
    assert sorted(round(p.north - gate_north, 6) for p in crossing) == [-1.0, 1.0]
    assert "Gate crossed successfully." in texts(result)


def test_cross_gate_fails_without_gate_buoys(make_world: WorldFactory, missions_path: Path) -> None:
    add_mission(missions_path, "cross gate south", 2, -10.0, 10.0, radius=4.0)
    _, executor = make_world()
    result = executor.run_task("cross gate south")
    assert result.status == "FAILURE"
    assert result.reason == "Mission FAILED - gate buoy NOT found"
    assert result.failed_step == "first gate buoy found"


def test_find_buoy_success_and_failure(make_world: WorldFactory, missions_path: Path) -> None:
    add_mission(missions_path, "find red buoy B", 5, -10.0, -10.0, radius=6.0, color="red")
    add_mission(missions_path, "find red buoy A", 5, -10.0, 10.0, radius=5.0, color="red")
    world, executor = make_world()
    missed = executor.run_task("find red buoy A")
    assert missed.status == "FAILURE" and missed.reason == "Mission FAILED - target buoy NOT found"
    found = executor.run_task("find red buoy B")
    assert found.succeeded, found.reason
    assert world.objects.of_color("red") and "The red buoy was found - survey stopped." in texts(found)
    assert world.sim.busy is False


def test_make_move_plan_a_fails_like_the_thesis_failure_context(make_world: WorldFactory) -> None:
    _, executor = make_world()
    result = executor.run_task("make move black A")
    assert result.status == "FAILURE"
    assert texts(result) == [
        "Mission 1 started.",
        "Mission reset initiated.",
        "Move mission started.",
        "Checking mission memory for buoy information.",
        "Loaded 0 buoys from mission memory.",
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
    assert result.failed_step == "buoy found"
    assert any(is_status_change(e) for e in result.events)


def test_make_move_plan_b_searches_then_moves_and_later_moves_use_memory(make_world: WorldFactory) -> None:
    world, executor = make_world()
    black = executor.run_task("make move black B")
    assert black.succeeded, black.reason
    lines = texts(black)
    assert "Buoy not in memory - executing FindBuoy mission..." in lines
    assert [line for line in lines if line.startswith("Move point")] == [
        f"Move point {k} of 4 reached." for k in (1, 2, 3, 4)
    ]
    buoy = world.objects.of_color("black")[0].position
    move = [m for m in world.marks if m.kind == "move"][-1].points
    assert all(abs(buoy.distance_to(p) - 1.5) < 1e-9 for p in move)
    assert world.sim.state.position.distance_to(move[-1]) <= 0.3
    # The survey that found black also saw red: its move starts from memory, without a survey.
    if world.objects.of_color("red"):
        red = executor.run_task("make move red A")
        assert red.succeeded and "Buoy position loaded from memory." in texts(red)
        assert "Survey operations are underway." not in texts(red)
    assert executor.memory["buoys_found"] == world.objects.colors()


def test_map_area_needs_every_buoy(make_world: WorldFactory, tmp_path: Path) -> None:
    _, executor = make_world()
    plan_a = executor.run_task("map buoy area A")
    assert plan_a.status == "FAILURE" and plan_a.reason == "Mission FAILED - 0 of 3 buoys found"
    plan_b = executor.run_task("map buoy area B")
    assert plan_b.succeeded, plan_b.reason
    assert "All 3 buoys of the area were found." in texts(plan_b)
    # A fourth buoy outside area B: the same survey now fails.
    scenario = tmp_path / "scenario.yaml"
    scenario.write_text(
        default_scenario_path()
        .read_text()
        .replace("buoys:\n", "buoys:\n  - {color: green, north: -18.0, east: -18.0}\n")
    )
    world2, executor2 = make_world(scenario)
    missing = executor2.run_task("map buoy area B")
    assert missing.status == "FAILURE" and missing.reason == "Mission FAILED - 3 of 4 buoys found"
    assert not world2.objects.of_color("green")


def test_stop_aborts_the_running_mission(make_world: WorldFactory) -> None:
    world, executor = make_world()
    calls = 0

    def operator_stops() -> bool:
        nonlocal calls
        calls += 1
        if calls == 5:  # a stop message arrives mid-survey
            world.stop("stop_mission received")
        return bool(world.stop_requested())

    result = executor.run_task("central survey", should_stop=operator_stops)
    assert result.status == "ABORTED"
    assert world.history[-1].status == "ABORTED" and world.history[-1].reason == "stop_mission received"
    assert not world.sim.busy and world.sim.state.speed == 0.0
    # The next mission starts normally.
    assert executor.run_task("go to NE goal").succeeded


def test_stop_message_runs_no_tree(make_world: WorldFactory) -> None:
    world, executor = make_world()
    assert world.is_stop("stop_mission")
    with pytest.raises(Exception, match="has no subtree"):
        executor.run_task("stop_mission")
    assert world.stop("idle") is False  # nothing was running


def test_world_follows_a_memory_cleared_between_tasks(make_world: WorldFactory) -> None:
    world, executor = make_world()
    assert executor.run_task("map buoy area B").succeeded
    executor.memory.update({"buoys_found": ["red"]})  # the operator clears all but red
    result = executor.run_task("make move black B")
    assert result.succeeded
    assert "Loaded 1 buoys from mission memory." in texts(result)
    assert "Buoy not in memory - executing FindBuoy mission..." in texts(result)
    assert set(world.objects.colors()) >= {"red", "black"}


def test_snapshot_survives_json_and_drops_buoys_the_scenario_lacks(make_world: WorldFactory) -> None:
    world, executor = make_world()
    assert executor.run_task("map buoy area B").succeeded
    saved = json.loads(json.dumps(world.snapshot()))
    saved["found"].append({**saved["found"][0], "id": "not-in-this-scenario", "color": "green"})
    fresh, fresh_executor = make_world()
    fresh.restore(saved)
    assert fresh.snapshot() == world.snapshot()
    fresh_executor.memory.update({"buoys_found": executor.memory["buoys_found"]})  # as the manager restores it
    move = fresh_executor.run_task("make move red A")
    assert move.succeeded and "Buoy position loaded from memory." in texts(move)


def test_a_snapshot_saved_before_missions_and_track_were_kept_still_restores(make_world: WorldFactory) -> None:
    world, executor = make_world()
    assert executor.run_task("map buoy area B").succeeded
    saved = json.loads(json.dumps(world.snapshot()))
    for key in ("history", "marks", "track"):
        del saved[key]
    fresh, _ = make_world()
    fresh.restore(saved)
    assert fresh.sim.state.position == world.sim.state.position and len(fresh.objects.found) == len(world.objects.found)
    assert fresh.history == [] and fresh.marks == [] and [p.time for p in fresh.sim.track][-1] == world.sim.time
