"""The simulator's parts: geodesy, guidance patterns, path follower and vehicle, perception, safe area."""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import replace

import pytest
from zeno_ros.sim.follower import FollowerSettings, PathFollower
from zeno_ros.sim.geodesy import NE, GeoPoint, LocalFrame, wrap_angle
from zeno_ros.sim.guidance import DEFAULT_SPACING, GuidanceManager, lawnmower, spiral
from zeno_ros.sim.perception import Buoy, Perception, PerceptionSettings
from zeno_ros.sim.safety import rectangle
from zeno_ros.sim.scenario import load_scenario
from zeno_ros.sim.simulator import Simulator
from zeno_ros.sim.vehicle import VehicleLimits, VehicleState, ZenoVehicle


def test_flat_earth_round_trip_and_scale() -> None:
    frame = LocalFrame(GeoPoint(44.09585808, 9.86488406))
    point = NE(12.5, -7.25)
    geo = frame.to_geo(point)
    back = frame.to_local(geo)
    assert back.north == pytest.approx(point.north, abs=1e-6)
    assert back.east == pytest.approx(point.east, abs=1e-6)
    # One metre north is about 1/111 km of a degree of latitude.
    assert frame.to_geo(NE(1.0, 0.0)).latitude - 44.09585808 == pytest.approx(1 / 111_320, rel=0.01)


def _distance_to_path(point: NE, path: tuple[NE, ...]) -> float:
    best = math.inf
    for a, b in itertools.pairwise(path):
        dn, de = b.north - a.north, b.east - a.east
        length2 = dn * dn + de * de
        t = (
            0.0
            if length2 == 0
            else max(0.0, min(1.0, ((point.north - a.north) * dn + (point.east - a.east) * de) / length2))
        )
        best = min(best, point.distance_to(NE(a.north + t * dn, a.east + t * de)))
    return best


@pytest.mark.parametrize("pattern", ["lawnmower", "spiral"])
def test_survey_patterns_pass_within_half_spacing_of_every_point(pattern: str) -> None:
    center, radius = NE(3.0, -2.0), 5.0
    path = (
        lawnmower(center, radius, DEFAULT_SPACING, NE(-20.0, -20.0))
        if pattern == "lawnmower"
        else spiral(center, radius, DEFAULT_SPACING)
    )
    worst = 0.0
    for i in range(-10, 11):
        for j in range(-10, 11):
            point = NE(center.north + i * radius / 10, center.east + j * radius / 10)
            if center.distance_to(point) <= radius:
                worst = max(worst, _distance_to_path(point, path))
    # Perception sees 1 m ahead; a buoy this close to the path is met inside the field of view.
    assert worst <= DEFAULT_SPACING / 2 + 0.05


def test_lawnmower_is_entered_from_outside_at_the_nearest_end() -> None:
    center = NE(0.0, 0.0)
    path = lawnmower(center, 4.0, 1.0, start=NE(-10.0, -10.0))
    assert path[0].north < 0 and path[0].east < 0
    assert center.distance_to(path[0]) >= 3.9
    assert spiral(center, 4.0, 1.0)[0] == center


def test_vehicle_reaches_goal_then_yaw_within_limits() -> None:
    limits = VehicleLimits(max_speed=1.0, max_yaw_rate=math.radians(60))
    vehicle = ZenoVehicle(limits, VehicleState())
    follower = PathFollower(FollowerSettings(acceptance_radius=0.3))
    follower.follow([NE(5.0, 5.0)], final_yaw=math.radians(-90))
    for _ in range(2000):
        error = follower.error(vehicle.state)
        if error is None:
            break
        vehicle.control(error, 0.05)
        assert vehicle.state.speed <= limits.max_speed + 1e-9
        assert abs(vehicle.state.yaw_rate) <= limits.max_yaw_rate + 1e-9
    assert follower.done
    assert vehicle.state.position.distance_to(NE(5.0, 5.0)) <= 0.3
    assert abs(wrap_angle(vehicle.state.yaw - math.radians(-90))) <= math.radians(3)


def test_perception_range_and_field_of_view() -> None:
    buoys = [Buoy("ahead", "red", NE(0.9, 0.0)), Buoy("side", "white", NE(0.0, 0.9)), Buoy("far", "black", NE(1.1, 0))]
    perception = Perception(PerceptionSettings(), buoys)
    seen = perception.observe(VehicleState(yaw=0.0), 0.0)
    # 90 degrees off the nose is outside a 120-degree field of view; 1.1 m is out of range.
    assert [d.buoy.id for d in seen] == ["ahead"]
    assert perception.observe(VehicleState(yaw=0.0), 0.1) == []  # reported once
    turned = perception.observe(VehicleState(yaw=math.radians(80)), 0.2)
    assert [d.buoy.id for d in turned] == ["side"]


def test_perception_fault_injection_is_seeded_and_off_by_default() -> None:
    buoy = Buoy("b", "red", NE(0.5, 0.0))
    never = Perception(PerceptionSettings(miss_probability=1.0), [buoy])
    assert never.observe(VehicleState(), 0.0) == []
    noisy = [
        Perception(PerceptionSettings(position_noise_m=0.2, seed=7), [buoy]).observe(VehicleState(), 0) for _ in "ab"
    ]
    assert noisy[0][0].position == noisy[1][0].position != buoy.position
    exact = Perception(PerceptionSettings(), [buoy]).observe(VehicleState(), 0.0)
    assert exact[0].position == buoy.position


def test_safe_area_contains_edges_and_rejects_outside() -> None:
    area = rectangle(NE(-1.0, -1.0), NE(1.0, 1.0))
    assert area.contains(NE(0.0, 0.0)) and area.contains(NE(1.0, 0.0))
    assert not area.contains(NE(1.01, 0.0))
    assert area.first_outside([NE(0, 0), NE(2, 2), NE(3, 3)]) == NE(2, 2)


def test_simulator_uses_fixed_steps_and_realtime_paces() -> None:
    scenario = load_scenario()
    sim = Simulator(scenario)
    sim.execute(GuidanceManager().goal(NE(3.0, 0.0)))
    started = time.perf_counter()
    report = sim.run(10_000)
    assert report.done and sim.time == pytest.approx(sim.steps * scenario.time_step)
    assert time.perf_counter() - started < 1.0  # no sleeps: simulated seconds pass much faster
    paced = Simulator(replace(scenario, time_step=0.05), realtime=True)
    paced.execute(GuidanceManager().goal(NE(5.0, 0.0)))
    started = time.perf_counter()
    paced.run(5)
    assert time.perf_counter() - started >= 0.15  # 4 steps after the anchoring one, 0.05 s each
