"""`mmf new-vehicle NAME --ros-link`: a YAML-only vehicle that, installed as a wheel, is known by name and runs live.

The scaffold holds no Python: the spec, the link file, the tags table, ``msg/`` and a pyproject whose
``mmframework.vehicles`` entry point names the package that holds them as data. Built into a wheel and
installed into a folder of its own, `mmf validate NAME` finds it (and checks its link), and `mmf send NAME
--ros` drives the string-topic glider of ``glider_vehicle.py``, whose topics the scaffold's defaults name.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest
from ros_graph import RosGraph

from mmframework.cli import main

GLIDER = Path(__file__).resolve().parent / "glider_vehicle.py"


def test_the_scaffold_is_yaml_only_and_validates(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["new-vehicle", "reef_glider", "--ros-link", "--dir", str(tmp_path)]) == 0
    root = tmp_path / "reef_glider"
    files = sorted(p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file())
    assert not [f for f in files if f.endswith(".py")]
    assert "src/reef_glider/ros_link.yaml" in files and "src/reef_glider/tags.yaml" in files
    assert "src/reef_glider/msg/README.md" in files
    assert (
        '[project.entry-points."mmframework.vehicles"]\nreef_glider = "reef_glider"'
        in (root / "pyproject.toml").read_text()
    )
    capsys.readouterr()
    assert main(["validate", str(root / "src" / "reef_glider" / "vehicle.yaml")]) == 0
    assert "ros_link.yaml: ok (topics: starts std_msgs/String on /reef_glider/start_mission" in capsys.readouterr().out
    assert main(["--plugins-dir", str(tmp_path), "validate", "reef_glider"]) == 0  # known by name from a folder


def test_an_installed_wheel_is_known_by_name_and_runs_live(ros_graph: RosGraph, tmp_path: Path) -> None:
    assert main(["new-vehicle", "glider", "--ros-link", "--dir", str(tmp_path)]) == 0
    own = tmp_path / "glider" / "src" / "glider" / "msg" / "glider_msgs"
    own.mkdir()
    (own / "Ping.msg").write_text("string text\n")  # a vehicle's own type ships with it
    wheels, site = tmp_path / "wheels", tmp_path / "site"
    pip = [sys.executable, "-m", "pip", "-q", "--disable-pip-version-check"]
    subprocess.run(
        [*pip, "wheel", "--no-deps", "--no-build-isolation", "-w", str(wheels), str(tmp_path / "glider")],
        check=True,
        capture_output=True,
        timeout=300,
    )
    (wheel,) = wheels.glob("*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert {
        "glider/vehicle.yaml",
        "glider/ros_link.yaml",
        "glider/tags.yaml",
        "glider/msg/glider_msgs/Ping.msg",
    } <= set(names)
    assert not [n for n in names if n.endswith(".py")]
    subprocess.run(
        [*pip, "install", "--no-deps", "--target", str(site), str(wheel)], check=True, capture_output=True, timeout=300
    )
    env = {**ros_graph.env, "PYTHONPATH": str(site)}
    env.pop("MMF_PLUGINS_DIR", None)
    work = tmp_path / "work"
    work.mkdir()

    def mmf(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [sys.executable, "-m", "mmframework", *args], cwd=work, env=env, capture_output=True, text=True, timeout=120
        )

    validated = mmf("validate", "glider")
    assert validated.returncode == 0, validated.stderr
    assert f"{site / 'glider' / 'ros_link.yaml'}: ok (topics:" in validated.stdout
    glider = ros_graph.spawn([sys.executable, str(GLIDER)], "scaffold-glider.log")
    try:
        deadline = time.monotonic() + 60
        while "glider ready" not in (ros_graph.home / "scaffold-glider.log").read_text():
            assert glider.poll() is None and time.monotonic() < deadline
            time.sleep(0.05)
        time.sleep(0.3)
        sent = mmf("send", "glider", "--ros", "hold position", "report status")
    finally:
        glider.terminate()
        glider.wait(30)
    assert sent.returncode == 0, sent.stdout + sent.stderr
    assert (
        sent.stdout.count("-> SUCCESS") == 2
        and "memory completed_missions: hold position, report status" in sent.stdout
    )
    assert os.fspath(site) not in sent.stderr
