"""Fixtures of the live ROS tests: one private roscore per module, stopped by PID when the module ends."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

from ros_graph import RosGraph, require_ros


@pytest.fixture(scope="module")
def ros_graph(tmp_path_factory: pytest.TempPathFactory) -> Iterator[RosGraph]:
    require_ros()
    graph = RosGraph(Path(tmp_path_factory.mktemp("ros_home")))
    try:
        graph.start_master()
        yield graph
    finally:
        graph.stop_all()
