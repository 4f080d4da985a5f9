"""RAMI's scene: a logical view of what the vehicle knows, growing as the operations acquire knowledge."""

from __future__ import annotations

from rami_poc.scene import rami_scene
from rami_poc.world import make_world

from mmframework.scene import Line, Marker, Polygon, Scene, Text


def _legends(scene: Scene) -> set[str | None]:
    return {s.legend for s in scene.shapes}


def test_a_fresh_world_shows_only_the_vehicle_and_its_status() -> None:
    world = make_world()
    scene = rami_scene(world)
    assert _legends(scene) == {"vehicle", None}
    assert [s.label for s in scene.shapes if isinstance(s, Text)] == [
        "sensors on: none",
        "valve open; ring untouched",
    ]


def test_knowledge_appears_as_the_operations_acquire_it() -> None:
    world = make_world()
    world.receive_waypoint()
    world.plan_path_to_waypoint()
    world.follow_path()
    while world.gate is None:
        world.search_yellow_buoy()
    pipelines = world.search_pipelines()
    world.select_pipeline(pipelines[0])
    scene = rami_scene(world)
    assert {"waypoint", "gate", "buoy found", "pipeline structure"} <= _legends(scene)
    vehicle = next(s for s in scene.shapes if isinstance(s, Marker) and s.legend == "vehicle")
    assert vehicle.at == (world.position[1], world.position[0])
    gate = next(s for s in scene.shapes if isinstance(s, Line) and s.legend == "gate")
    assert gate.points[0] == (world.gate.left[1], world.gate.left[0])
    target = next(s for s in scene.shapes if isinstance(s, Polygon) and s.label and "(target)" in s.label)
    assert f"pipeline {pipelines[0].console_marker}" in (target.label or "")
    assert "sensors on: camera, sonar, receiver" in {s.label for s in scene.shapes if isinstance(s, Text)}
