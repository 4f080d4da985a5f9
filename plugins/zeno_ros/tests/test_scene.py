"""Zeno's scene: the map `--plot` and the web console draw, built from the world as the missions change it."""

from __future__ import annotations

from pathlib import Path

from zeno_ros.scene import FOUND, NOT_FOUND, zeno_scene

from mmframework.plugins import PluginHost
from mmframework.scene import Circle, Line, Marker, Polygon, Scene
from mmframework.scene.plot import draw_scene

from .conftest import WorldFactory


def _vehicle(scene: Scene) -> Marker:
    return next(s for s in scene.shapes if isinstance(s, Marker) and s.symbol == "arrow")


def _buoys(scene: Scene, outline: str) -> list[Marker]:
    return [
        s for s in scene.shapes if isinstance(s, Marker) and s.legend and "buoy" in s.legend and s.colour == outline
    ]


def test_a_fresh_world_shows_the_safe_area_the_gate_and_no_buoy_found(make_world: WorldFactory) -> None:
    world, _ = make_world()
    scene = zeno_scene(world)
    safe = next(s for s in scene.shapes if isinstance(s, Polygon))
    assert safe.points == [(v.east, v.north) for v in world.scenario.safe_area.vertices]
    assert any(isinstance(s, Line) and s.legend == "gate" for s in scene.shapes)
    assert len(_buoys(scene, NOT_FOUND)) == len(world.scenario.all_buoys) and not _buoys(scene, FOUND)
    assert _vehicle(scene).at == (world.sim.state.east, world.sim.state.north)
    assert scene.title == "no missions"


def test_missions_move_the_vehicle_draw_the_track_the_survey_and_the_buoys_found(make_world: WorldFactory) -> None:
    world, executor = make_world()
    start = _vehicle(zeno_scene(world)).at
    assert executor.run_task("go to received goal").status == "SUCCESS"
    assert executor.run_task("central survey").status == "SUCCESS"
    assert executor.run_task("cross gate").status == "SUCCESS"
    scene = zeno_scene(world)
    assert _vehicle(scene).at != start
    track = next(s for s in scene.shapes if isinstance(s, Line) and s.legend == "Zeno track")
    assert len(track.points) == len(world.sim.track) > 2
    assert any(isinstance(s, Circle) and s.legend == "survey area" for s in scene.shapes)
    assert any(isinstance(s, Marker) and s.legend == "goal" for s in scene.shapes)
    found = [b for b in world.scenario.all_buoys if world.objects.has(b.id)]
    assert found and len(_buoys(scene, FOUND)) == len(found)
    assert scene.title == "go to received goal, central survey, cross gate"


def test_the_hook_gives_the_scene_and_it_plots_and_serialises(
    plugin_host: PluginHost, make_world: WorldFactory, tmp_path: Path
) -> None:
    world, _ = make_world()
    spec = plugin_host.load_vehicle("zeno_ros")
    scene = plugin_host.vehicle_for(spec).describe_scene(world)
    assert scene is not None
    assert Scene.model_validate(scene.to_json_dict()) == scene
    png = draw_scene(scene, tmp_path / "map.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
