"""Fixtures of the confidence tests: the toy vehicle spec and a host with the lookup backend."""

from __future__ import annotations

from pathlib import Path

import pytest

import mmframework
from mmframework.hookspecs import RegisterBackend
from mmframework.plugins import PluginHost
from mmframework.spec import load_spec
from mmframework.spec.models import VehicleSpec
from mmframework.testing.lookup import LookupBackend

TOY_SPEC = Path(__file__).with_name("toy_vehicle.yaml")


class LookupPlugin:
    """A test plugin contributing the deterministic backend through the backend hook."""

    @mmframework.hookimpl
    def mmf_register_model_backends(self, register: RegisterBackend) -> None:
        register("lookup", LookupBackend)


@pytest.fixture
def toy_spec() -> VehicleSpec:
    """The toy gate vehicle."""
    return load_spec(TOY_SPEC)


@pytest.fixture
def host() -> PluginHost:
    """A fresh host: built-ins plus the lookup-backend plugin, no entry points."""
    h = PluginHost()
    h.pm.register(LookupPlugin(), name="lookup_plugin")
    return h.load(entry_points=False)
