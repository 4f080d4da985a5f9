"""The registration hooks every vehicle plugin writes, in one helper: its spec from package data, its leaves.

A plugin module assigns the two hook implementations it returns::

    mmf_register_vehicles, mmf_register_behaviours = vehicle_plugin(
        "rami_poc", package="rami_poc", behaviours="rami_poc.behaviours:register"
    )

The behaviours are named as ``"module:function"`` and imported when the hook runs, so loading the plugin for
``mmf --help`` imports no leaf (nor py_trees).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from importlib.resources import as_file, files
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

from mmframework import hookimpl

if TYPE_CHECKING:
    from mmframework.hookspecs import RegisterBehaviour, RegisterVehicle

SPEC_FILE = "vehicle.yaml"


class VehicleRegistration(NamedTuple):
    """The two registration hooks of one vehicle plugin, to assign at the plugin module's top level."""

    mmf_register_vehicles: Callable[[RegisterVehicle], None]
    mmf_register_behaviours: Callable[[RegisterBehaviour], None]


def package_spec(package: str, spec_file: str = SPEC_FILE) -> Path:
    """The vehicle spec a package ships as data (``importlib.resources``)."""
    with as_file(files(package) / spec_file) as path:
        return Path(path)


def vehicle_plugin(
    name: str, *, package: str, behaviours: str | None = None, spec_file: str = SPEC_FILE
) -> VehicleRegistration:
    """The ``mmf_register_vehicles`` and ``mmf_register_behaviours`` hooks of a vehicle plugin.

    Args:
        name: the vehicle name to register.
        package: the package holding the spec as data.
        behaviours: ``"module:function"`` of a function that takes the ``register`` callback and registers the
            plugin's leaves; None registers none.
        spec_file: the spec's file name inside ``package``.
    """

    @hookimpl
    def mmf_register_vehicles(register: RegisterVehicle) -> None:
        register(name, package_spec(package, spec_file))

    @hookimpl
    def mmf_register_behaviours(register: RegisterBehaviour) -> None:
        if behaviours is None:
            return
        module, _, function = behaviours.partition(":")
        getattr(importlib.import_module(module), function)(register)

    return VehicleRegistration(mmf_register_vehicles, mmf_register_behaviours)


__all__ = ["VehicleRegistration", "package_spec", "vehicle_plugin"]
