"""Link files (ros_link.yaml): zeno's own loads; bad ones are one line naming the file and the field."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from mmframework.link.errors import LinkSpecError
from mmframework.link.spec import link_path_for, load_link
from mmframework.plugins import make_host

ZENO_LINK = Path(make_host().spec_path("zeno_ros")).parent / "ros_link.yaml"


def test_zeno_link_fills_simm_fields_from_missions_yaml() -> None:
    link = load_link(ZENO_LINK)
    fields = link.fields_of("go to NW goal")
    assert fields["name"] == "go to NW goal" and fields["mission_tag"] == 1 and "description" not in fields
    assert link.is_stop("stop_mission") and not link.is_stop("go to NW goal")
    assert link.expand(["make move A"]) == ["make move black A", "make move red A", "make move white A"]


def _write(tmp_path: Path, text: str) -> Path:
    (tmp_path / "missions.yaml").write_text("missions:\n  go: {kind: 1}\n  halt: {kind: 4}\n")
    path = tmp_path / "ros_link.yaml"
    path.write_text(text)
    return path


GOOD = """transport: ros1
start: {topic: /start, type: my_msgs/Start, table: missions.yaml, id_field: id, stop_fields: {kind: 4}}
status: {topic: /status, type: my_msgs/Status, id_field: id, state_field: state}
heartbeat: {topic: /odom, type: nav_msgs/Odometry}
"""


def test_a_yaml_only_port_loads(tmp_path: Path) -> None:
    link = load_link(_write(tmp_path, GOOD))
    assert link.fields_of("go") == {"kind": 1} and link.is_stop("halt")
    assert link.file.timeouts.link_lost_s == 3.0


@pytest.mark.parametrize(
    ("text", "match"),
    [
        (GOOD.replace("ros1", "ros3"), r"ros_link.yaml: transport: Input should be 'ros1'"),
        (GOOD.replace("id_field: id, stop", "stop"), r"ros_link.yaml: start.id_field: Field required"),
        (GOOD + "extra: 1\n", r"ros_link.yaml: extra: Extra inputs are not permitted"),
        (GOOD.replace("table: missions.yaml", "table: none.yaml"), r"none.yaml: cannot read the link file"),
        ("transport: [", r"ros_link.yaml:1: not valid YAML"),
    ],
)
def test_bad_link_files_name_file_and_field(tmp_path: Path, text: str, match: str) -> None:
    with pytest.raises(LinkSpecError, match=match):
        load_link(_write(tmp_path, text))


def test_unknown_tag_and_missing_link_file(tmp_path: Path) -> None:
    with pytest.raises(LinkSpecError, match=r"no mission 'nope' \(known: go, halt\)"):
        load_link(_write(tmp_path, GOOD)).fields_of("nope")
    with pytest.raises(LinkSpecError, match=r"no link file"):
        link_path_for(tmp_path / "vehicle.yaml", tmp_path / "absent.yaml")


def test_help_does_not_load_rospy() -> None:
    code = "import sys; from mmframework.cli import main; main(['vehicle', '--help']); print('rospy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip().endswith("False") and "--ros" in out
