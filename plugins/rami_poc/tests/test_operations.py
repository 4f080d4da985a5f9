"""Every RAMI operation on the real World: its success and the real failures it can hit.

The trees are the bundled spec's, the leaves the plugin's, the World the one make_world builds from a
bundled scenario; nothing is mocked.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import pytest
from py_trees.common import Status

from mmframework.bt.task_events import events_as_sentences
from mmframework.spec.models import VehicleSpec

from .conftest import Mission, lines

MakeMission = Callable[..., Mission]


# --------------------------------------------------------------------------- TBM-1: waypoint


def test_acquire_target(mission: MakeMission) -> None:
    m = mission()
    result = m.run("acquire target")
    assert result.status == "SUCCESS" and result.ticks == 3
    assert m.memory["target_acquired"] is True and m.world.waypoints == [(20.0, 5.0, 3.0)]
    assert lines(result) == [
        "Receiver activated, waiting for the waypoint.",
        "Target acquired: waypoint at N 20.0 m, E 5.0 m, depth 3.0 m.",
    ]


def test_acquire_target_fails_when_nothing_is_sent(mission: MakeMission) -> None:
    m = mission("no_pipeline")
    result = m.run("acquire target")
    assert result.status == "FAILURE"
    assert lines(result).count("Task FAILED - no waypoint received") == 3  # the retry tried three times
    assert result.failed_step == "acquire target"
    assert m.memory["target_acquired"] is False


def test_acquire_target_retries_lost_messages(mission: MakeMission) -> None:
    m = mission("murky_water")
    result = m.run("acquire target")
    assert result.status == "SUCCESS" and result.ticks == 9
    assert lines(result).count("Task FAILED - no waypoint received") == 2
    assert m.memory["target_acquired"] is True


def test_move_to_waypoint(mission: MakeMission) -> None:
    m = mission()
    m.run_all("acquire target")
    result = m.run("move to waypoint")
    assert result.status == "SUCCESS"
    assert m.world.position == (20.0, 5.0, 3.0)
    # 20.6 m at 1 m/s: the arrival waits for the mission clock, not for a tick count.
    assert result.finished - result.started == pytest.approx(22.0)
    assert lines(result)[-1] == "Waypoint reached. Vehicle at N 20.0 m, E 5.0 m, depth 3.0 m."


def test_move_to_waypoint_fails_without_a_waypoint(mission: MakeMission) -> None:
    result = mission().run("move to waypoint")
    assert result.status == "FAILURE" and result.failed_step == "compute path to waypoint"
    assert lines(result) == ["Task FAILED - no waypoint to reach"]


# --------------------------------------------------------------------------- TBM-1: gate


def test_find_yellow_buoy_twice_finds_the_gate(mission: MakeMission) -> None:
    m = mission()
    first, second = m.run_all("find yellow buoy", "find yellow buoy")
    assert first.memory_changes == {"yellow_buoys": (0, 1)}
    assert lines(first)[-1] == "Gate partial: 1 of 2 yellow buoys known."
    assert second.memory_changes == {"yellow_buoys": (1, 2)}
    assert lines(second)[-1].startswith("Gate found: both yellow buoys known, centre at N 30.")
    assert m.world.gate is not None


def test_find_yellow_buoy_fails_when_the_gate_is_known(mission: MakeMission) -> None:
    m = mission(memory={"yellow_buoys": 2})
    result = m.run("find yellow buoy")
    assert result.status == "FAILURE" and result.failed_step == "check gate incomplete"
    assert lines(result) == ["Task FAILED - both yellow buoys are already known"]


def test_find_yellow_buoy_fails_when_no_more_are_there(mission: MakeMission) -> None:
    m = mission("no_pipeline")  # a gate with one yellow buoy only
    m.run_all("find yellow buoy")
    result = m.run("find yellow buoy")
    assert result.status == "FAILURE" and result.failed_step == "search yellow buoy"
    assert lines(result).count("No yellow buoy detected") == 3
    assert m.memory["yellow_buoys"] == 1


@pytest.mark.parametrize(("seed", "status", "misses"), [(0, "SUCCESS", 2), (5, "FAILURE", 3)])
def test_find_yellow_buoy_in_murky_water(seed: int, status: str, misses: int, mission: MakeMission) -> None:
    result = mission("murky_water", seed=seed).run("find yellow buoy")
    assert result.status == status
    assert lines(result).count("No yellow buoy detected") == misses


def test_pass_through(mission: MakeMission) -> None:
    m = mission()
    m.run_all("find yellow buoy", "find yellow buoy")
    result = m.run("pass through")
    assert result.status == "SUCCESS"
    assert m.world.position[0] > 32  # beyond the gate line at N 30 m
    assert lines(result)[-1].startswith("Gate crossed. Vehicle at N 33.")


def test_pass_through_fails_when_the_gate_is_unknown(mission: MakeMission) -> None:
    m = mission()
    m.run_all("find yellow buoy")
    result = m.run("pass through")
    assert result.status == "FAILURE" and result.ticks == 1
    assert events_as_sentences(result) == [
        "Task 'pass through' started.",
        "Task FAILED - gate position unknown",
        "Step 'check gate known' failed.",
        "Task 'pass through' failed.",
    ]


# --------------------------------------------------------------------------- TBM-1: buoy area


def test_survey_marks_potential_buoys(mission: MakeMission) -> None:
    m = mission()
    result = m.run("survey")
    assert result.status == "SUCCESS" and result.ticks == 4
    assert result.memory_changes == {"potential_buoys": (False, True)}
    assert lines(result) == [
        "Survey operations are underway.",
        "Survey completed: 4 potential buoys detected in the buoy area.",
    ]


def test_survey_of_an_empty_area_succeeds_and_finds_nothing(mission: MakeMission) -> None:
    m = mission("empty_area")
    result = m.run("survey")
    assert result.status == "SUCCESS"
    assert m.memory["potential_buoys"] is False and result.memory_changes == {}
    assert lines(result)[-1] == "Survey completed: no potential buoys in the buoy area."


def test_map_area_verifies_buoys_and_reacts_to_colours(mission: MakeMission) -> None:
    m = mission()
    m.run_all("survey")
    result = m.run("map area")
    assert result.status == "SUCCESS"
    assert [b.colour for b in m.world.buoys] == ["red", "green", "blue"]
    assert all(b.image for b in m.world.buoys)
    said = lines(result)
    assert said[0] == "Mapping the buoy area: 4 potential buoys to verify."
    assert "turning around it clockwise." in said[1] and said[1].startswith("Red buoy verified at")
    assert "turning around it counterclockwise." in said[2]
    assert said[4].endswith("is not a buoy.")
    assert said[-1] == "Buoy area mapped: 3 buoys (red, green, blue)."
    assert result.memory_changes == {"potential_buoys": (True, False)}


@pytest.mark.parametrize("scenario", ["default", "empty_area"])
def test_map_area_fails_without_potential_buoys(scenario: str, mission: MakeMission) -> None:
    m = mission(scenario)
    m.run_all("survey")
    if scenario == "default":
        m.run_all("map area")  # the potential buoys are buoys on the map now
    result = m.run("map area")
    assert result.status == "FAILURE" and lines(result) == ["Task FAILED - no potential buoys to map"]


# --------------------------------------------------------------------------- TBM-2: pipeline


def test_find_given_pipeline(mission: MakeMission) -> None:
    m = mission()
    result = m.run("find given pipeline")
    assert result.status == "SUCCESS"
    assert lines(result) == [
        "Survey for pipeline ID 7 is underway.",
        "Pipeline ID 3 found, not the requested one.",
        "Pipeline ID 7 found.",
    ]
    assert m.memory["pipeline_found"] is True
    assert m.world.target_pipeline is not None and m.world.target_pipeline.console_marker == 7


def test_find_given_pipeline_fails_without_any_pipeline(mission: MakeMission) -> None:
    result = mission("no_pipeline").run("find given pipeline")
    assert result.status == "FAILURE"
    assert lines(result)[-1] == "Task FAILED - no pipeline structure found"


def _with_pipeline_parameter(spec: VehicleSpec) -> VehicleSpec:
    data = spec.model_dump()
    for op in data["operations"]:
        if op["tag"] == "find given pipeline":
            op["parameters"] = [{"name": "pipeline_id", "type": "int", "default": None}]
    return VehicleSpec.model_validate(data)


def test_find_given_pipeline_takes_the_id_from_the_operation_parameters(mission: MakeMission) -> None:
    base = mission()
    m = mission(spec=_with_pipeline_parameter(base.spec))
    result = m.run("find given pipeline", {"pipeline_id": 9})
    assert result.status == "FAILURE"
    assert lines(result)[:3] == [
        "Survey for pipeline ID 9 is underway.",
        "Pipeline ID 3 found, not the requested one.",
        "Pipeline ID 7 found, not the requested one.",
    ]
    assert result.reason == "Task FAILED - pipeline ID 9 not found"
    assert m.run("find given pipeline", {"pipeline_id": 3}).status == "SUCCESS"


def test_check_yellow_pipe(mission: MakeMission) -> None:
    m = mission()
    m.run_all("find given pipeline")
    result = m.run("check yellow pipe")
    assert result.status == "SUCCESS"
    assert lines(result) == ["No damage marker on the left pipe.", "Damage marker found on the right pipe: 12 x 4 cm."]
    assert result.memory_changes == {"damaged_pipe_found": (False, True)}


def test_check_yellow_pipe_fails_without_the_pipeline(mission: MakeMission) -> None:
    result = mission().run("check yellow pipe")
    assert result.status == "FAILURE" and lines(result) == ["Task FAILED - pipeline structure unknown"]


def test_check_yellow_pipe_fails_when_no_pipe_is_damaged(mission: MakeMission) -> None:
    m = mission("deep_start")
    m.run_all("find given pipeline")
    result = m.run("check yellow pipe")
    assert result.status == "FAILURE"
    assert lines(result)[-1] == "Task FAILED - no damage marker on the yellow pipes"
    assert m.memory["damaged_pipe_found"] is False


def test_close_valve(mission: MakeMission) -> None:
    m = mission()
    m.run_all("find given pipeline", "check yellow pipe")
    result = m.run("close valve")
    assert result.status == "SUCCESS" and lines(result) == ["Valve grabbed, turning it off.", "Valve closed."]
    assert m.memory["valve_closed"] is True and m.world.valve_closed
    assert lines(m.run("close valve")) == ["Valve already closed."]


def test_close_valve_needs_the_damaged_pipe(mission: MakeMission) -> None:
    m = mission()
    m.run_all("find given pipeline")
    result = m.run("close valve")
    assert result.status == "FAILURE" and result.failed_step == "check damaged pipe known"
    assert lines(result) == ["Task FAILED - damaged pipe unknown"]
    assert lines(mission().run("close valve")) == ["Task FAILED - pipeline structure unknown"]


def test_close_valve_fails_when_the_valve_is_stuck(mission: MakeMission) -> None:
    m = mission("murky_water", seed=1)
    m.run_all("find given pipeline", "check yellow pipe")
    result = m.run("close valve")
    assert result.status == "FAILURE" and result.reason == "Task FAILED - valve stuck, it cannot be turned"
    assert m.memory["valve_closed"] is False


def test_catch_ring(mission: MakeMission) -> None:
    m = mission()
    m.run_all("find given pipeline", "check yellow pipe")
    result = m.run("catch ring")
    assert result.status == "SUCCESS"
    assert lines(result) == ["In contact with the ring.", "Ring removed from its housing."]
    assert result.memory_changes == {"ring": ("untouched", "grabbed")}


def test_catch_ring_leaves_it_touched_when_it_is_stuck(mission: MakeMission) -> None:
    m = mission("murky_water", seed=1)
    m.run_all("find given pipeline", "check yellow pipe")
    result = m.run("catch ring")
    assert result.status == "FAILURE" and result.failed_step == "pull ring"
    assert m.memory["ring"] == "touched"
    assert lines(result)[-1] == "Task FAILED - ring stuck in its housing"


def test_catch_ring_needs_the_damaged_pipe(mission: MakeMission) -> None:
    result = mission().run("catch ring")
    assert result.status == "FAILURE" and result.failed_step == "check pipeline known"


# --------------------------------------------------------------------------- TBM-2: main pipe, surface


def test_check_main_pipe(mission: MakeMission) -> None:
    m = mission()
    result = m.run("check main pipe")
    assert result.status == "SUCCESS"
    assert lines(result)[-2:] == [
        "Red marker found 2.5 m along the main pipe.",
        "Green marker found 6 m along the main pipe.",
    ]
    assert result.memory_changes == {"main_pipe_found": (False, True), "main_pipe_markers_found": (False, True)}


def test_check_main_pipe_without_markers(mission: MakeMission) -> None:
    m = mission("murky_water", seed=1)
    result = m.run("check main pipe")
    assert result.status == "SUCCESS" and lines(result)[-1] == "No markers found on the main pipe."
    assert m.memory["main_pipe_found"] is True and m.memory["main_pipe_markers_found"] is False


def test_check_main_pipe_fails_without_a_main_pipe(mission: MakeMission) -> None:
    result = mission("no_pipeline").run("check main pipe")
    assert result.status == "FAILURE" and lines(result).count("Task FAILED - main pipe not found") == 2


def test_surface_with_the_ring(mission: MakeMission) -> None:
    m = mission()
    m.run_all("find given pipeline", "check yellow pipe", "catch ring")
    depth = m.world.depth  # the console's depth as the vehicle measured it, about 6 m
    result = m.run("surface")
    assert result.status == "SUCCESS" and m.world.depth == 0
    assert lines(result) == [f"Surfacing from {depth:.1f} m.", "At the surface with the ring."]
    # At 0.5 m/s the ascent follows the mission clock: ceil(depth / 0.5) s, plus the last tick.
    assert result.finished - result.started == math.ceil(depth / 0.5) + 1
    assert lines(m.run("surface")) == ["Already at the surface."]


def test_surface_times_out_on_mission_time(mission: MakeMission) -> None:
    m = mission("deep_start")
    result = m.run("surface")
    assert result.status == "FAILURE"
    assert result.finished - result.started == pytest.approx(301.0)
    assert lines(result)[-2:] == ["Surfacing interrupted at 50.0 m.", "'surface' timed out after 300 s of mission time"]
    assert m.world.depth == pytest.approx(50.0)


# --------------------------------------------------------------------------- memory


def test_clear_memory_forgets_memory_and_knowledge(mission: MakeMission) -> None:
    m = mission()
    m.run_all(
        "acquire target",
        "find yellow buoy",
        "find yellow buoy",
        "survey",
        "find given pipeline",
        "check yellow pipe",
        "close valve",
    )
    result = m.run("clear memory")
    assert result.status == "SUCCESS" and lines(result) == ["Mission memory cleared."]
    assert m.memory.as_dict() == {f.name: f.default for f in m.spec.memory}
    assert m.world.gate is None and m.world.waypoints == [] and m.world.interesting_points == []
    assert m.world.valve_closed  # what the vehicle did to the world stays done
    assert m.run("pass through").status == "FAILURE"


def test_a_restored_memory_is_adopted_by_the_world(mission: MakeMission) -> None:
    # e.g. a session resumed from its saved state: the memory knows the gate, a fresh World does not.
    m = mission(memory={"target_acquired": True, "yellow_buoys": 2})
    result = m.run("pass through")
    assert result.status == "SUCCESS"
    assert m.world.gate is not None and m.world.waypoints == [(20.0, 5.0, 3.0)]


def test_stop_mid_step_aborts_and_changes_nothing(mission: MakeMission) -> None:
    m = mission()
    calls = 0

    def stop_after_two_ticks() -> bool:
        nonlocal calls
        calls += 1
        return calls > 2

    result = m.run("survey", should_stop=stop_after_two_ticks)
    assert result.status == "ABORTED" and result.ticks == 2
    assert m.memory["potential_buoys"] is False and m.world.interesting_points == []
    assert m.executor.tree("survey").root.status == Status.INVALID


def test_stop_while_following_a_path(mission: MakeMission) -> None:
    m = mission()
    m.run_all("acquire target")
    result = m.run("move to waypoint", should_stop=lambda: m.world.clock.now() >= 10)
    assert result.status == "ABORTED"
    assert lines(result)[-1] == "Path following interrupted."
    assert m.world.position == (0.0, 0.0, 2.0)


def test_tbm1_and_tbm2_in_one_mission(mission: MakeMission) -> None:
    m = mission(seed=3)
    m.run_all(
        "acquire target",
        "move to waypoint",
        "find yellow buoy",
        "find yellow buoy",
        "pass through",
        "survey",
        "map area",
        "find given pipeline",
        "check yellow pipe",
        "close valve",
        "catch ring",
        "check main pipe",
        "surface",
    )
    assert m.memory.as_dict() == {
        "target_acquired": True,
        "yellow_buoys": 2,
        "potential_buoys": False,
        "pipeline_found": True,
        "damaged_pipe_found": True,
        "valve_closed": True,
        "ring": "grabbed",
        "main_pipe_found": True,
        "main_pipe_markers_found": True,
    }
    assert m.world.memory_view() == m.memory.as_dict()
