"""The missions file: thesis tags, aliases, errors with file and line, hot reload, available operations."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from zeno_ros.errors import MissionsFileError, ScenarioError, UnknownMissionError
from zeno_ros.missions import MISSIONS_ENV, MissionsFile, default_missions_path, load_missions
from zeno_ros.sim.scenario import default_scenario_path, load_scenario
from zeno_ros.simm import MissionType

from mmframework.plugins import PluginHost
from mmframework.spec.models import VehicleSpec

from .conftest import WorldFactory, texts

# Thesis 7.2: the real system's output patterns, minus 'skip' (the spec's own operation).
THESIS_TAGS = {
    "NE quadrant survey",
    "NW quadrant survey",
    "SE quadrant survey",
    "SW quadrant survey",
    "central survey",
    "cross gate",
    "go to NE goal",
    "go to NW goal",
    "go to SE goal",
    "go to SW goal",
    "go to received goal",
    "make move A",
    "make move B",
    "map buoy area A",
    "map buoy area B",
    "stop_mission",
}


def test_bundled_file_has_the_thesis_tags_and_example() -> None:
    config = load_missions(default_missions_path())
    assert set(config.tags) >= THESIS_TAGS
    nw = config.resolve("go to NW goal")  # the SIMM example of thesis 6.2
    assert (nw.mission_tag, nw.latitude, nw.longitude, nw.radius, nw.use_yaw) == (1, 44.09594791, 9.86475898, 2.0, True)
    assert nw.description == "Goal NW - Northwest subarea center"
    assert config.is_stop("stop_mission")


def test_aliases_expand_to_per_colour_moves() -> None:
    config = load_missions(default_missions_path())
    assert config.expand(["cross gate", "make move A"]) == [
        "cross gate",
        "make move black A",
        "make move red A",
        "make move white A",
    ]
    with pytest.raises(UnknownMissionError, match="unknown mission 'make move green A'"):
        config.expand(["make move green A"])
    with pytest.raises(UnknownMissionError, match="is an alias of make move black B"):
        config.resolve("make move B")


INVALID_EDITS = [
    (
        "    radius: 8.0",
        "    radius: -1",
        r"missions\.yaml:\d+: missions\.NW quadrant survey\.radius: .*greater than 0",
    ),
    (
        "    radius: 8.0",
        "    radius: 8.0\n    speed: 2",
        r"missions\.yaml:\d+: missions\.NW quadrant survey\.speed: unknown key",
    ),
    ('    color: "white"', '    color: ""', r"missions\.yaml:\d+: missions\.make move white A: .*needs a color"),
    (
        '"make move red A", "make move white A"]',
        '"make move red A", "make move pink A"]',
        r"missions\.yaml:\d+: aliases\.make move A\.2: unknown mission 'make move pink A'",
    ),
    (
        "    mission_tag: 4",
        "    mission_tag: 9",
        r"missions\.yaml:\d+: missions\.stop_mission\.mission_tag: Input should be",
    ),
    ("missions:", "missions: !!python/name:os.system", r"missions\.yaml:\d+: tag refused"),
    ("missions:", "missions: [", r"missions\.yaml:\d+: YAML syntax error"),
]


@pytest.mark.parametrize(("old", "new", "message"), INVALID_EDITS)
def test_invalid_edit_is_one_line_with_file_line_and_field(
    missions_path: Path, old: str, new: str, message: str
) -> None:
    missions_path.write_text(missions_path.read_text().replace(old, new, 1))
    with pytest.raises(MissionsFileError, match=message) as info:
        load_missions(missions_path)
    assert "\n" not in str(info.value)


def test_line_number_points_at_the_bad_field(missions_path: Path) -> None:
    lines = missions_path.read_text().splitlines()
    index = next(i for i, line in enumerate(lines) if "go to SE goal" in line) + 7  # its radius line
    assert lines[index].strip().startswith("radius:")
    lines[index] = "    radius: zero"
    missions_path.write_text("\n".join(lines) + "\n")
    with pytest.raises(MissionsFileError) as info:
        load_missions(missions_path)
    assert re.search(rf"missions\.yaml:{index + 1}: missions\.go to SE goal\.radius: ", str(info.value))


def test_hot_reload_between_dispatches(make_world: WorldFactory, missions_path: Path) -> None:
    world, executor = make_world()
    first = executor.run_task("go to NE goal")
    assert first.succeeded
    ne = world.sim.state.position
    # Move the goal 4 m south; the next dispatch must use it without a restart.
    text = missions_path.read_text()
    moved = world.to_geo(type(ne)(ne.north - 4.0, ne.east))
    block = text.index('"go to NE goal"')
    head, tail = text[:block], text[block:]
    tail = re.sub(r"latitude: [\d.]+", f"latitude: {moved.latitude:.8f}", tail, count=1)
    missions_path.write_text(head + tail)
    second = executor.run_task("go to NE goal")
    assert second.succeeded
    assert world.sim.state.position.distance_to(type(ne)(ne.north - 4.0, ne.east)) <= 0.35
    # A mission added to the file is available at the next dispatch.
    missions_path.write_text(
        missions_path.read_text().replace(
            "aliases:",
            '  "go home":\n    mission_tag: 1\n    latitude: 44.09585808\n    longitude: 9.86488406\n'
            '    description: "Goal home - back to the origin"\naliases:',
        )
    )
    assert "go home" in world.expand(["go home"])
    assert world.missions.current.resolve("go home").description == "Goal home - back to the origin"


def test_invalid_edit_keeps_last_good_configuration(make_world: WorldFactory, missions_path: Path) -> None:
    world, executor = make_world()
    assert executor.run_task("go to NW goal").succeeded
    missions_path.write_text(missions_path.read_text().replace("    radius: 2.0", "    radius: -2.0", 1))
    result = executor.run_task("go to SW goal")
    assert result.succeeded  # the last good file is still in force
    assert world.config_problem is not None
    assert re.search(r"missions\.yaml:\d+: missions\.go to NW goal\.radius:", world.config_problem)
    warning = next(t for t in texts(result) if t.startswith("Invalid missions file edit ignored"))
    assert "go to NW goal.radius" in warning
    # Fixing the file clears the problem.
    missions_path.write_text(missions_path.read_text().replace("    radius: -2.0", "    radius: 2.0", 1))
    world.reload()
    assert world.config_problem is None


def test_first_load_of_an_invalid_file_raises(tmp_path: Path) -> None:
    bad = tmp_path / "missions.yaml"
    bad.write_text("missions: {}\n")
    with pytest.raises(MissionsFileError, match=r"missions\.yaml:1: missions: .*at least 1"):
        MissionsFile(bad).reload()
    with pytest.raises(MissionsFileError, match="file not found"):
        MissionsFile(tmp_path / "none.yaml").reload()


def test_extra_operations_read_the_file_at_every_call(
    plugin_host: PluginHost, spec: VehicleSpec, missions_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv(MISSIONS_ENV, str(missions_path))
    ops = {op.tag: op for op in plugin_host.vehicle_for(spec).extra_operations()}
    assert set(ops) >= THESIS_TAGS
    assert ops["cross gate"].subtree == MissionType.PASS_THROUGH_GATE.subtree == "pass_through_gate"
    assert ops["stop_mission"].subtree is None and ops["make move A"].subtree is None
    assert all(op.subtree is None or op.subtree in spec.behavior_trees for op in ops.values())
    missions_path.write_text(missions_path.read_text().replace('"central survey"', '"centre survey"'))
    tags = [op.tag for op in plugin_host.vehicle_for(spec).extra_operations()]
    assert "centre survey" in tags and "central survey" not in tags
    other = spec.model_copy(update={"vehicle": spec.vehicle.model_copy(update={"name": "other"})})
    assert plugin_host.vehicle_for(other).extra_operations() == []


def test_scenario_errors_name_file_line_and_field(tmp_path: Path) -> None:
    bad = tmp_path / "scenario.yaml"
    bad.write_text(
        "origin: {latitude: 44.0, longitude: 9.0}\nsafe_area: [{north: 0, east: 0}, {north: 1, east: 0},"
        " {north: 1, east: 1}]\ngate: [{north: 0.5, east: 0.2}, {north: 0.5}]\n"
        "buoy_area: {north: 0, east: 0, radius: 1}\n"
    )
    with pytest.raises(ScenarioError, match=r"scenario\.yaml:3: gate\.1: north and east go together"):
        load_scenario(bad)
    text = default_scenario_path().read_text()
    bad.write_text(text + "wind: 3\n")
    with pytest.raises(ScenarioError, match=rf"scenario\.yaml:{len(text.splitlines()) + 1}: wind: unknown key"):
        load_scenario(bad)
