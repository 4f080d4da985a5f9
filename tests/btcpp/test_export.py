"""`mmf tree VEHICLE [TAG] --format btcpp [-o FILE]`: the XML's trees, references and TreeNodesModel."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from btcpp_helpers import EXAMPLES, ROOT, VEHICLES, export_to, task_operations

from mmframework.btcpp import export_btcpp
from mmframework.cli import main
from mmframework.plugins import PluginHost
from mmframework.spec.btcpp import BTCPP_BUILTINS, XmlElement, read_document
from mmframework.spec.loader import load_spec, one_file_data


def _elements(element: XmlElement) -> list[XmlElement]:
    return [element, *(e for child in element.children for e in _elements(child))]


@pytest.mark.parametrize("vehicle", VEHICLES)
def test_a_tree_per_tag_and_subtree_and_a_model_entry_per_leaf(vehicle: str, host: PluginHost, tmp_path: Path) -> None:
    spec, xml = export_to(host, vehicle, tmp_path)
    document = read_document(xml, str(xml))
    tags = [op.tag for op in task_operations(host, spec) if op.subtree is not None]
    assert set(document.trees) == {*tags, *spec.behavior_trees}
    assert document.main is None
    for tag in tags:  # a tag's tree runs its operation's subtree
        op = next(o for o in task_operations(host, spec) if o.tag == tag)
        body = document.trees[tag].children[0]
        assert (body.tag, body.attrs.get("ID")) == ("SubTree", op.subtree) or tag == op.subtree
    used = {e.tag for tree in document.trees.values() for e in _elements(tree)[1:]}
    leaves = used - BTCPP_BUILTINS
    assert leaves and leaves == {k for k, m in document.models.items() if m.kind in {"Action", "Condition"}}
    for tree in document.trees.values():
        for element in _elements(tree)[1:]:
            if element.tag in leaves:
                declared = document.models[element.tag].ports
                assert set(element.attrs) - {"name"} <= set(declared), element.describe()


def test_memory_is_ports_with_blackboard_references(host: PluginHost, tmp_path: Path) -> None:
    _, xml = export_to(host, "rami_poc", tmp_path)
    text = xml.read_text(encoding="utf-8")
    assert '<rami.search_yellow_buoy yellow_buoys="{yellow_buoys}"/>' in text
    document = read_document(xml, str(xml))
    port = document.models["rami.search_yellow_buoy"].ports["yellow_buoys"]
    assert (port.direction, port.type, port.default) == ("output", "int", "{yellow_buoys}")
    survey = document.models["rami.find_given_pipeline"].ports
    assert (survey["ticks"].type, survey["ticks"].default, survey["pipeline_id"].default) == ("int", "4", "json:null")


def test_subtree_references_and_custom_decorators(host: PluginHost, tmp_path: Path) -> None:
    _, xml = export_to(host, "zeno_ros", tmp_path)
    document = read_document(xml, str(xml))
    fallback = document.trees["go_to_waypoint"].children[0]
    assert fallback.tag == "Fallback" and fallback.children[-1].attrs == {"ID": "mission_failed"}
    assert document.trees["mission_failed"].children[0].tag == "ForceFailure"

    data = one_file_data(ROOT / "plugins" / "rami_poc" / "src" / "rami_poc" / "vehicle.yaml")
    data["behavior_trees"]["survey"] = {
        "type": "one_shot",
        "child": {"type": "running_is_failure", "child": data["behavior_trees"]["survey"]},
    }
    (tmp_path / "vehicle.yaml").write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    spec = load_spec(tmp_path / "vehicle.yaml")
    text = export_btcpp(spec, host, spec.operations, only="survey")
    assert "<OneShot>\n      <RunningIsFailure>\n        <rami.survey" in text
    assert '<Decorator ID="OneShot"/>' in text and '<Decorator ID="RunningIsFailure"/>' in text


def test_cli_writes_one_tag_with_what_it_reaches(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "catch_ring.xml"
    assert main(["tree", "rami_poc", "catch ring", "--format", "btcpp", "-o", str(out)]) == 0
    assert capsys.readouterr().out == f"wrote {out}\n"
    document = read_document(out, str(out))
    assert document.main == "catch ring"
    assert list(document.trees) == ["catch ring", "at_damaged_pipe", "catch_ring"]
    assert set(document.models) == {
        "rami.check_pipeline_known",
        "rami.check_damaged_pipe_known",
        "rami.touch_ring",
        "rami.pull_ring",
    }


def test_cli_prints_a_subtree_by_name(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tree", "rami_poc", "surface", "--format", "btcpp"]) == 0
    text = capsys.readouterr().out
    assert text.startswith(
        '<?xml version="1.0" encoding="UTF-8"?>\n<root BTCPP_format="4" main_tree_to_execute="surface">'
    )
    assert '<Timeout name="surface within 5 minutes" msec="300000">' in text


def test_cli_hull_inspector_from_the_examples(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "hull.xml"
    assert main(["--plugins-dir", str(EXAMPLES), "tree", "hull_inspector", "--format", "btcpp", "-o", str(out)]) == 0
    assert '<SubTree ID="underwater"/>' in out.read_text(encoding="utf-8")


def test_cli_refuses_a_folder_as_output(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tree", "rami_poc", "--format", "btcpp", "-o", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and str(tmp_path) in err


@pytest.mark.parametrize(
    ("change", "expected"),
    [
        (
            lambda d: d["operations"].append({"tag": "map_area", "description": "x", "subtree": "survey"}),
            r"task tag 'map_area' is also the name of subtree 'map_area'; BT\.CPP needs one ID per BehaviorTree",
        ),
        (
            lambda d: d["behavior_trees"]["surface"].update(duration=0.0004),
            r"a timeout of 0\.0004 s is not a whole number of milliseconds",
        ),
        (
            lambda d: d["behavior_trees"]["move_to_waypoint"]["children"][1]["params"].update(report="{done}"),
            r"parameter 'report' = '\{done\}' would read as a blackboard entry in BT\.CPP",
        ),
    ],
    ids=["tag named like another subtree", "sub-millisecond timeout", "blackboard-like text"],
)
def test_what_btcpp_cannot_carry_is_one_line(
    change: object, expected: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    data = one_file_data(ROOT / "plugins" / "rami_poc" / "src" / "rami_poc" / "vehicle.yaml")
    change(data)  # type: ignore[operator]
    path = tmp_path / "vehicle.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    out = tmp_path / "out.xml"
    assert main(["tree", str(path), "--format", "btcpp", "-o", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert re.search(expected, err), err
    assert not out.exists()
