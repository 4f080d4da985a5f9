"""The plugin's hooks: vehicle, behaviours, world."""

from __future__ import annotations

from rami_poc.behaviours import BEHAVIOURS
from rami_poc.world import World, scenario_path

from mmframework.plugins import PluginHost


def test_behaviours_are_registered_by_the_plugin(plugin_host: PluginHost) -> None:
    registry = plugin_host.behaviours()
    for name in BEHAVIOURS:
        assert registry.owners[name] == "rami_poc"
    assert registry.owners["core.succeed"] == "builtins"


def test_every_operation_but_skip_has_a_subtree(plugin_host: PluginHost) -> None:
    spec = plugin_host.load_vehicle("rami_poc")
    assert [op.tag for op in spec.operations if op.subtree is None] == ["skip"]
    used = {leaf for leaf in BEHAVIOURS if leaf in (plugin_host.spec_path("rami_poc").read_text())}
    assert used == set(BEHAVIOURS)  # no registered leaf is left unused by the bundled trees


def test_make_world_defaults_to_the_default_scenario(plugin_host: PluginHost) -> None:
    spec = plugin_host.load_vehicle("rami_poc")
    world = plugin_host.vehicle_for(spec).make_world(None, 3)
    assert isinstance(world, World) and world.seed == 3 and len(world.scenario.gate.buoys) == 2
    empty = plugin_host.vehicle_for(spec).make_world(scenario_path("empty_area"), 0)
    assert empty.scenario.buoy_area.objects == []


def test_make_world_leaves_other_vehicles_alone(plugin_host: PluginHost) -> None:
    other = plugin_host.load_vehicle("zeno_ros")
    assert not isinstance(plugin_host.vehicle_for(other).make_world(None, 0), World)
