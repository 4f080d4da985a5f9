"""Link files (ros_link.yaml): zeno's loads; statuses read by fields or a pattern; definitions through genmsg.

The malformed link files are the corpus of tests/reliability/test_malformed_links.py; here the parts that hold
without a ROS graph: the table, the state words, the pattern, and the message definitions genmsg reads.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest
from ros_graph import require_ros

from mmframework.link.errors import LinkSpecError
from mmframework.link.spec import StatusSection, link_path_for, load_link
from mmframework.link.status import StatusReading, read_status
from mmframework.plugins import make_host

ZENO_LINK = Path(make_host().spec_path("zeno_ros")).parent / "ros_link.yaml"
GLIDER_LINK = Path(__file__).resolve().parents[2] / "examples" / "ros_links" / "string_glider" / "ros_link.yaml"


def test_zeno_link_fills_simm_fields_from_missions_yaml() -> None:
    link = load_link(ZENO_LINK)
    fields = link.fields_of("go to NW goal")
    assert fields["name"] == "go to NW goal" and fields["mission_tag"] == 1 and "description" not in fields
    assert link.is_stop("stop_mission") and not link.is_stop("go to NW goal")
    assert link.expand(["make move A"]) == ["make move black A", "make move red A", "make move white A"]
    assert link.file.transport == "ros1" and link.file.start.give_up == "cancel"


def test_unknown_tag_and_missing_link_file(tmp_path: Path) -> None:
    with pytest.raises(LinkSpecError, match=r"no mission 'nope' \(known: go to NW goal, "):
        load_link(ZENO_LINK).fields_of("nope")
    with pytest.raises(LinkSpecError, match=r"no link file"):
        link_path_for(tmp_path / "vehicle.yaml", tmp_path / "absent.yaml")


def test_the_glider_status_is_read_with_its_pattern() -> None:
    status = load_link(GLIDER_LINK).file.status  # type: ignore[union-attr]
    assert read_status(status, SimpleNamespace(data="survey_box:RUNNING")) == StatusReading(
        None, "survey_box", "RUNNING", "RUNNING", ""
    )
    assert read_status(status, SimpleNamespace(data="goto_wp1:FAILURE")).state == "FAILURE"  # type: ignore[union-attr]
    assert read_status(status, SimpleNamespace(data="survey_box:PAUSED")).state is None  # type: ignore[union-attr]
    assert (
        read_status(status, SimpleNamespace(data="no colon")) == "status 'no colon' does not match the link's pattern"
    )


def test_state_words_map_through_the_table_and_ids_must_be_integers() -> None:
    section = StatusSection(
        topic="/s",
        type="x/S",
        text_field="data",
        pattern=r"(?P<id>\w+) (?P<tag>\w+) (?P<state>\w+)( (?P<reason>.*))?",
        states={"ACTIVE": "RUNNING", "DONE": "SUCCESS", "CANCELLED": "ABORTED"},
    )
    reading = read_status(section, SimpleNamespace(data="7 dive CANCELLED operator said so"))
    assert reading == StatusReading(7, "dive", "CANCELLED", "ABORTED", "operator said so")
    assert read_status(section, SimpleNamespace(data="seven dive DONE")) == "status id 'seven' is no integer"


def test_genmsg_definitions_match_installed_and_catkin_md5() -> None:
    require_ros()
    import actionlib.msg

    from mmframework.link.ros1.definitions import load_definition
    from mmframework.link.ros1.messages import message_class

    # The .action derivation (as catkin's genaction writes it) gives actionlib's own TestAction md5.
    folder = Path(__file__).resolve().parent / "msg_fixture"
    for part in ("Action", "ActionGoal", "ActionResult", "ActionFeedback", "Goal", "Result", "Feedback"):
        derived = message_class(f"actionlib/Test{part}", (folder,))
        assert derived._md5sum == getattr(actionlib.msg, f"Test{part}")._md5sum, part
    # A shipped .msg with an installed dependency: genmsg's full text carries std_msgs/Header after it.
    zeno = load_definition("zeno_msgs/SetInfoMissionManager", (ZENO_LINK.parent / "msg",))
    assert zeno.fields["mission_id"] == "uint32" and zeno.fields["header"] == "std_msgs/Header"
    assert "\nMSG: std_msgs/Header\n" in zeno.full_text
    with pytest.raises(LinkSpecError, match=r"message type 'nope/Nothing': no installed package has it"):
        load_definition("nope/Nothing")


def test_help_does_not_load_rospy() -> None:
    code = "import sys; from mmframework.cli import main; main(['vehicle', '--help']); print('rospy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip().endswith("False") and "--ros" in out
