"""The vehicle catalogue: one ``Vehicle`` per loaded vehicle, and the checks the host runs when it loads one."""

from __future__ import annotations

from .vehicle import NoHooks, Vehicle, VehicleHooks, as_vehicle, longest_tag_run

__all__ = ["NoHooks", "Vehicle", "VehicleHooks", "as_vehicle", "longest_tag_run"]
