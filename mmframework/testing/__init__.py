"""Pytest fixtures for plugin authors (a ``pytest11`` plugin): fresh plugin hosts and loaded specs."""

from __future__ import annotations

import os
from collections.abc import Iterator

import pytest

from mmframework.plugins import PluginHost, make_host


@pytest.fixture
def plugin_host() -> Iterator[PluginHost]:
    """A fresh plugin host with built-ins and installed entry points; never shared between tests."""
    yield make_host()


@pytest.fixture(autouse=True)
def _clear_py_trees_blackboard() -> Iterator[None]:
    """py_trees keeps a global blackboard; clear it around every test so state never leaks."""
    yield
    try:
        import py_trees
    except ImportError:  # pragma: no cover - py_trees is a dependency
        return
    py_trees.blackboard.Blackboard.enable_activity_stream(maximum_size=0)
    py_trees.blackboard.Blackboard.clear()


@pytest.fixture(autouse=True)
def _restore_blas_threads() -> Iterator[None]:
    """``mmf``'s ``main`` sets ``OPENBLAS_NUM_THREADS``; put it back so no test's environment depends on the order."""
    before = os.environ.get("OPENBLAS_NUM_THREADS")
    yield
    if before is None:
        os.environ.pop("OPENBLAS_NUM_THREADS", None)
    else:
        os.environ["OPENBLAS_NUM_THREADS"] = before
