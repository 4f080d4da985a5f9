"""Helpers of the BT.CPP tests: the three vehicles (hull_inspector from examples/) and their exports."""

from __future__ import annotations

from pathlib import Path

from mmframework.btcpp import export_btcpp
from mmframework.plugins import PluginHost
from mmframework.spec.models import Operation, VehicleSpec

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
VEHICLES = ["rami_poc", "zeno_ros", "hull_inspector"]


def task_operations(host: PluginHost, spec: VehicleSpec) -> list[Operation]:
    """Every operation of the vehicle, a plugin's extra ones included."""
    return [*spec.operations, *host.vehicle_for(spec).extra_operations()]


def export_to(host: PluginHost, vehicle: str, folder: Path) -> tuple[VehicleSpec, Path]:
    """The vehicle's spec and its whole export written to ``folder/<vehicle>.xml``."""
    spec = host.load_vehicle(vehicle)
    path = folder / f"{vehicle}.xml"
    path.write_text(export_btcpp(spec, host, task_operations(host, spec)), encoding="utf-8")
    return spec, path
