"""What the link's commands print, without a ROS graph: the hint when a live-only vehicle is sent to in-process."""

from __future__ import annotations

from pathlib import Path

import pytest

from mmframework.cli import main

ROOT = Path(__file__).resolve().parents[2]


def test_a_vehicle_without_a_world_is_told_to_add_ros(capsys: pytest.CaptureFixture[str]) -> None:
    spec = ROOT / "examples" / "ros_links" / "actionlib_auv" / "vehicle.yaml"
    assert main(["send", str(spec), "survey area"]) == 1
    err = capsys.readouterr().err.strip()
    assert err == (
        "error: vehicle 'actionlib_auv' has no world to run missions on in-process (no make_world for it); "
        "add --ros to send to the live vehicle through ros_link.yaml beside its spec"
    )
    lone = ROOT / "tests" / "reliability" / "links" / "vehicle.yaml"  # no ros_link.yaml beside it
    assert main(["send", str(lone), "go"]) == 1
    assert (
        "add --ros --link FILE to reach a live vehicle, or give its plugin a make_world hook" in capsys.readouterr().err
    )
