"""Hook implementations of the hull_inspector vehicle plugin."""

from __future__ import annotations

from pathlib import Path

import mmframework
from mmframework.hookspecs import RegisterBehaviour, RegisterVehicle

from .behaviours import HoldPosition


@mmframework.hookimpl
def register_vehicles(register: RegisterVehicle) -> None:
    register("hull_inspector", Path(__file__).with_name("vehicle.yaml"))


@mmframework.hookimpl
def register_behaviours(register: RegisterBehaviour) -> None:
    register("hull_inspector.hold_position", HoldPosition)
