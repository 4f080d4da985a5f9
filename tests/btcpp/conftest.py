"""Shared set-up of the BT.CPP tests: the three vehicles (hull_inspector from examples/) and the built checker."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from mmframework.plugins import PluginHost, make_host
from mmframework.testing.btcpp import checker_missing_reason, checker_path
from mmframework.testing.components import missing_component

sys.path.insert(0, str(Path(__file__).parent))

from btcpp_helpers import EXAMPLES


@pytest.fixture(autouse=True)
def _forget_example_modules() -> Iterator[None]:
    """Drop the ``hull_inspector`` modules a test imported from examples/: a later test (the porting guide's
    ``mmf new-vehicle hull_inspector``) must find no such module."""
    before = {m for m in sys.modules if m.split(".")[0] == "hull_inspector"}
    yield
    for module in [m for m in sys.modules if m.split(".")[0] == "hull_inspector" and m not in before]:
        del sys.modules[module]


@pytest.fixture
def host() -> PluginHost:
    """A fresh host with the bundled plugins and the hull_inspector example."""
    return make_host(EXAMPLES)


@pytest.fixture
def checker() -> Path:
    """The built ``mmf-btcpp-check``; skips (fails under CI=true) when ``make setup-btcpp`` could not build it."""
    path = checker_path()
    if path is None:
        missing_component(checker_missing_reason(), install="make setup-btcpp builds it (g++, cmake and PyPI needed)")
    return path
