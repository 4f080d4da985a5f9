"""Scenario files and the World's state machine."""

from __future__ import annotations

from pathlib import Path

import pytest
from rami_poc.world import SCENARIOS, ScenarioError, World, load_scenario, make_world, scenario_path


@pytest.mark.parametrize("name", SCENARIOS)
def test_bundled_scenarios_load(name: str) -> None:
    scenario = load_scenario(scenario_path(name))
    assert scenario.description


def test_default_scenario_places_every_object() -> None:
    s = load_scenario(scenario_path("default"))
    assert s.receiver.waypoint is not None and len(s.gate.buoys) == 2
    assert {o.colour for o in s.buoy_area.objects} == {"red", "green", "blue", None}
    given = next(p for p in s.pipelines.structures if p.id == s.pipelines.given_id)
    assert given.right.damage is not None and given.left.damage is None
    assert s.main_pipe is not None and [m.colour for m in s.main_pipe.markers] == ["red", "green"]


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("gate: {buoys: [[1, 2, 3]], colour: yellow}", r"bad\.yaml: gate\.colour: Extra inputs are not permitted"),
        ("gate: {buoys: [[0, 0, 0], [1, 1, 1], [2, 2, 2]]}", r"gate\.buoys: List should have at most 2 items"),
        ("detection_probability: 0", r"detection_probability: Input should be greater than 0"),
        (
            "pipelines: {structures: [{id: 1, position: [0, 0, 0]}, {id: 1, position: [1, 1, 1]}]}",
            r"pipeline IDs must be unique",
        ),
        (
            "main_pipe: {start: [0, 0, 0], end: [3, 4, 0], markers: [{colour: red, at: 6}]}",
            r"marker at 6\.0 m lies beyond the pipe's length of 5\.0 m",
        ),
        ("buoy_area: {objects: [{colour: purple, position: [0, 0, 0]}]}", r"buoy_area\.objects\.0\.colour"),
        ("- just\n- a list\n", r"a scenario is a mapping, got list"),
        ("gate: [unclosed\n", r"bad\.yaml:2: invalid YAML"),
        ("vehicle: !!python/object/apply:os.system [echo hi]\n", r"invalid YAML"),
    ],
)
def test_bad_scenarios_are_refused_with_the_field(text: str, match: str, tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ScenarioError, match=match):
        load_scenario(path)


def test_missing_scenario_and_unknown_bundled_name(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="scenario file not found"):
        load_scenario(tmp_path / "none.yaml")
    with pytest.raises(ScenarioError, match=r"unknown scenario 'moon' \(bundled: default, empty_area"):
        scenario_path("moon")


def test_an_empty_file_is_the_empty_area(tmp_path: Path) -> None:
    path = tmp_path / "empty.yaml"
    path.write_text("", encoding="utf-8")
    world = make_world(path)
    assert world.survey_area() == [] and world.receive_waypoint() is None


def test_seed_makes_readings_reproducible() -> None:
    a, b, c = make_world(seed=4), make_world(seed=4), make_world(seed=5)
    assert a.survey_area() == b.survey_area() != c.survey_area()


def test_world_structure_of_thesis_5_1_2() -> None:
    world = make_world()
    assert world.position == (0.0, 0.0, 2.0) and world.waypoints == []
    assert not (world.sensors.camera or world.sensors.sonar or world.sensors.receiver)
    world.receive_waypoint()
    assert world.sensors.receiver and world.target_acquired
    first, second = world.search_yellow_buoy(), world.search_yellow_buoy()
    assert first is not None and second is not None and world.search_yellow_buoy() is None
    assert world.gate is not None and world.gate.left == first.position
    path = world.plan_crossing_path(margin=2.0)
    assert path is not None and path[1] == world.gate.centre
    assert path[0][0] < 30 < path[2][0]  # approach from the south side, exit north


def test_assume_rejects_what_the_scenario_cannot_support() -> None:
    world = make_world(scenario_path("no_pipeline"))
    with pytest.raises(ScenarioError, match="no pipeline ID 7"):
        world.assume({"pipeline_found": True})
    with pytest.raises(ScenarioError, match="2 yellow buoys, the scenario has 1"):
        world.assume({"yellow_buoys": 2})
    with pytest.raises(ScenarioError, match="sends no waypoint"):
        world.assume({"target_acquired": True})
    with pytest.raises(ScenarioError, match="main pipe found, but the scenario has none"):
        world.assume({"main_pipe_found": True})
    with pytest.raises(ScenarioError, match="pipeline 7 has no damage"):
        make_world(scenario_path("deep_start")).assume({"pipeline_found": True, "damaged_pipe_found": True})


def test_assume_and_memory_view_agree() -> None:
    state = {
        "target_acquired": True,
        "yellow_buoys": 1,
        "potential_buoys": True,
        "pipeline_found": True,
        "damaged_pipe_found": True,
        "valve_closed": True,
        "ring": "touched",
        "main_pipe_found": True,
        "main_pipe_markers_found": True,
    }
    world = make_world()
    world.assume(state)
    assert world.memory_view() == state
    world.clear_knowledge()
    assert world.memory_view()["valve_closed"] is False  # forgotten with the damaged pipe
    assert world.valve_closed  # but still closed


def test_adopt_memory_keeps_a_world_that_agrees() -> None:
    world = make_world()
    buoy = world.search_yellow_buoy()
    assert isinstance(world, World) and buoy is not None
    world.adopt_memory(world.memory_view())
    assert world.buoys == [buoy]  # not rebuilt: the measured position is kept
    world.adopt_memory({"yellow_buoys": 0})
    assert world.buoys == []
