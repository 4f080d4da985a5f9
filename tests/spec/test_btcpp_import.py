"""Subtrees given as BT.CPP v4 XML (`{btcpp: FILE, id: ID}`): the round trip, and one clear line per bad file."""

from __future__ import annotations

import re
import sys
from collections.abc import Iterator
from pathlib import Path

import py_trees
import pytest
import yaml

from mmframework.bt.builder import build_tree
from mmframework.bt.context import LeafContext
from mmframework.bt.render import render_ascii
from mmframework.btcpp import export_btcpp
from mmframework.cli import main
from mmframework.errors import SpecError
from mmframework.plugins import PluginHost, make_host
from mmframework.spec.loader import load_spec, one_file_data

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
RAMI_SPEC = ROOT / "plugins" / "rami_poc" / "src" / "rami_poc" / "vehicle.yaml"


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
    return make_host(EXAMPLES)


def _shape(node: py_trees.behaviour.Behaviour) -> tuple[object, ...]:
    """A built node's class, name, settings and children, recursively: what a tick depends on."""
    # Plain settings only: a leaf's `memory` is its blackboard client, `memory` of a composite a flag.
    names = {"memory", "num_failures", "num_success", "duration", "ticks", "message", "field", "comparison"}
    plain = (bool, int, float, str, tuple, type(None))
    settings = {k: v for k, v in vars(node).items() if k in names and isinstance(v, plain)}
    policy = type(node.policy).__name__ if isinstance(node, py_trees.composites.Parallel) else None
    return (type(node).__name__, node.name, sorted(settings.items()), policy, tuple(_shape(c) for c in node.children))


@pytest.mark.parametrize("vehicle", ["rami_poc", "zeno_ros", "hull_inspector"])
def test_every_subtree_comes_back_from_its_xml_unchanged(
    vehicle: str, host: PluginHost, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = host.load_vehicle(vehicle)
    operations = [*spec.operations, *host.vehicle_for(spec).extra_operations()]
    (tmp_path / "trees.xml").write_text(export_btcpp(spec, host, operations), encoding="utf-8")
    data = one_file_data(host.spec_path(vehicle))
    data["behavior_trees"] = {name: {"btcpp": "trees.xml", "id": name} for name in spec.behavior_trees}
    (tmp_path / "vehicle.yaml").write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")

    back = load_spec(tmp_path / "vehicle.yaml")
    assert back.behavior_trees == spec.behavior_trees  # the spec models, node by node
    context = LeafContext(memory_defaults={f.name: f.default for f in spec.memory})
    for name in spec.behavior_trees:
        assert render_ascii(back, name) == render_ascii(spec, name)
        built = [_shape(build_tree(s, name, host, context)) for s in (spec, back)]
        assert built[0] == built[1], name
    # mmf validate, with the vehicle's plugins, accepts the spec whose trees all come from XML
    assert main(["--plugins-dir", str(EXAMPLES), "validate", str(tmp_path / "vehicle.yaml")]) == 0, capsys.readouterr()


def test_an_edited_xml_file_is_read_again(tmp_path: Path) -> None:
    _write_case(tmp_path, _tree('<core.log message="first"/>'))
    assert load_spec(tmp_path / "vehicle.yaml").behavior_trees["gate"].params["message"] == "first"  # type: ignore[union-attr]
    _write_case(tmp_path, _tree('<core.log message="second, and longer"/>'))
    assert load_spec(tmp_path / "vehicle.yaml").behavior_trees["gate"].params["message"] == "second, and longer"  # type: ignore[union-attr]


def test_a_hand_written_tree_with_generic_nodes_and_typed_ports(tmp_path: Path) -> None:
    xml = """<root BTCPP_format="4" main_tree_to_execute="Gate">
  <BehaviorTree ID="Gate">
    <ReactiveFallback name="gate or log">
      <Condition ID="core.check_memory" field="yellow_buoys" at_least="2"/>
      <Parallel success_count="1" failure_count="1">
        <Action ID="core.wait" ticks="4" seconds="1.5"/>
        <core.log message="007" level="WARN"/>
      </Parallel>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="core.log">
      <input_port name="message" type="std::string"/><input_port name="level" default="INFO"/>
    </Action>
  </TreeNodesModel>
</root>"""
    _write_case(tmp_path, xml, entry={"btcpp": "gate.xml"})
    tree = load_spec(tmp_path / "vehicle.yaml").behavior_trees["gate"]
    assert tree.model_dump(exclude_defaults=True) == {
        "type": "selector",
        "name": "gate or log",
        "memory": False,
        "children": [
            {"type": "behaviour", "behaviour": "core.check_memory", "params": {"field": "yellow_buoys", "at_least": 2}},
            {
                "type": "parallel",
                "policy": "success_on_one",
                "children": [
                    {"type": "behaviour", "behaviour": "core.wait", "params": {"ticks": 4, "seconds": 1.5}},
                    {"type": "behaviour", "behaviour": "core.log", "params": {"message": "007", "level": "WARN"}},
                ],
            },
        ],
    }


def _tree(body: str, *, model: str = "", trees: str = "") -> str:
    return (
        f'<root BTCPP_format="4">\n  <BehaviorTree ID="Gate">\n    {body}\n  </BehaviorTree>\n{trees}'
        f"  <TreeNodesModel>{model}</TreeNodesModel>\n</root>\n"
    )


def _write_case(
    folder: Path, xml: str, *, entry: dict[str, object] | None = None, extra: dict[str, object] | None = None
) -> Path:
    data = one_file_data(RAMI_SPEC)
    data["behavior_trees"]["gate"] = entry or {"btcpp": "gate.xml", "id": "Gate"}
    data["behavior_trees"].update(extra or {})
    data["operations"].append({"tag": "run gate", "description": "the imported tree", "subtree": "gate"})
    (folder / "gate.xml").write_text(xml, encoding="utf-8")
    (folder / "vehicle.yaml").write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return folder / "vehicle.yaml"


LOG = '<core.log message="hello"/>'
# (case, XML text or None for the valid tree, spec entry override, extra subtrees, expected message, line)
MALFORMED: list[tuple[str, str | None, dict[str, object] | None, dict[str, object] | None, str, int | None]] = [
    ("not XML", "this is not XML", None, None, r"gate\.xml:1: XML syntax error: syntax error", 1),
    (
        "unclosed",
        '<root BTCPP_format="4">\n  <BehaviorTree ID="Gate">\n',
        None,
        None,
        r"XML syntax error: no element found",
        3,
    ),
    (
        "doctype",
        '<?xml version="1.0"?>\n<!DOCTYPE root [<!ENTITY a "b">]>\n<root/>',
        None,
        None,
        r"gate\.xml:2: DOCTYPE refused",
        2,
    ),
    ("other root", '<trees BTCPP_format="4"/>', None, None, r"the top element must be <root>, got <trees>", 1),
    ("version 3", '<root BTCPP_format="3"/>', None, None, r"BTCPP_format must be \"4\", got '3'.*convert_v3_to_v4", 1),
    ("no version", "<root/>", None, None, r"BTCPP_format must be \"4\", got none", 1),
    (
        "tree without ID",
        '<root BTCPP_format="4"><BehaviorTree>' + LOG + "</BehaviorTree></root>",
        None,
        None,
        r"<BehaviorTree> without ID",
        1,
    ),
    (
        "two trees one ID",
        _tree(LOG, trees=f'  <BehaviorTree ID="Gate">{LOG}</BehaviorTree>\n'),
        None,
        None,
        r"two BehaviorTrees with ID 'Gate' \(also line 2\)",
        5,
    ),
    (
        "unknown ID",
        None,
        {"btcpp": "gate.xml", "id": "Gat"},
        None,
        r"vehicle\.yaml:\d+: behavior_trees\.gate\.id: no BehaviorTree 'Gat' in .*gate\.xml \(known: Gate\)",
        None,
    ),
    ("two children", _tree(LOG + LOG), None, None, r"<BehaviorTree ID=\"Gate\"> must have exactly one child, has 2", 2),
    (
        "unknown leaf",
        _tree('<rami.fly speed="2"/>'),
        None,
        None,
        r"gate\.xml:3: behavior_trees\.gate\.behaviour: unknown behaviour 'rami\.fly'",
        3,
    ),
    (
        "unsupported built-in",
        _tree("<IfThenElse>" + LOG * 2 + "</IfThenElse>"),
        None,
        None,
        r"<IfThenElse>: BT\.CPP's IfThenElse has no mmframework equivalent \(hint: supported built-ins: Fallback, Fo",
        3,
    ),
    (
        "script node",
        _tree('<Script code="x:=1"/>'),
        None,
        None,
        r"<Script>: BT\.CPP's Script has no mmframework equivalent",
        3,
    ),
    (
        "decorator with two children",
        _tree("<Inverter>" + LOG * 2 + "</Inverter>"),
        None,
        None,
        r"<Inverter>: a decorator needs exactly one child, has 2",
        3,
    ),
    (
        "retry without attempts",
        _tree(f"<RetryUntilSuccessful>{LOG}</RetryUntilSuccessful>"),
        None,
        None,
        r"<RetryUntilSuccessful>: missing port 'num_attempts'",
        3,
    ),
    (
        "attempts not a number",
        _tree(f'<RetryUntilSuccessful num_attempts="three">{LOG}</RetryUntilSuccessful>'),
        None,
        None,
        r"port 'num_attempts' must be an integer, got 'three'",
        3,
    ),
    (
        "no attempts",
        _tree(f'<Repeat num_cycles="0">{LOG}</Repeat>'),
        None,
        None,
        r"<Repeat>: num_cycles must be at least 1, got 0",
        3,
    ),
    (
        "sequence port",
        _tree(f'<Sequence speed="fast">{LOG}</Sequence>'),
        None,
        None,
        r"<Sequence>: Sequence has no port 'speed' \(ports: none but name\)",
        3,
    ),
    (
        "empty sequence",
        _tree('<Sequence name="nothing"/>'),
        None,
        None,
        r"<Sequence name=\"nothing\">: needs at least one child",
        3,
    ),
    (
        "parallel counts",
        _tree(f'<Parallel success_count="2">{LOG * 3}</Parallel>'),
        None,
        None,
        r"a Parallel with success_count=2, failure_count=1 has no mmframework equivalent",
        3,
    ),
    (
        "pre-condition",
        _tree('<core.log message="x" _skipIf="done"/>'),
        None,
        None,
        r"attribute '_skipIf' is not supported \(hint: BT\.CPP's pre- and post-condition",
        3,
    ),
    (
        "subtree ports",
        _tree('<SubTree ID="survey" speed="2"/>'),
        None,
        None,
        r"<SubTree ID=\"survey\">: SubTree ports are not supported \(speed\)",
        3,
    ),
    (
        "subtree cycle",
        _tree('<SubTree ID="Loop"/>', trees='  <BehaviorTree ID="Loop"><SubTree ID="Gate"/></BehaviorTree>\n'),
        None,
        {"loop": {"btcpp": "gate.xml", "id": "Loop"}},
        r"gate\.xml:3: behavior_trees\.gate\.subtree: subtree cycle gate -> loop -> gate",
        3,
    ),
    (
        "unknown subtree",
        _tree('<SubTree ID="Elsewhere"/>'),
        None,
        None,
        r"gate\.xml:3: behavior_trees\.gate\.subtree: unknown subtree 'Elsewhere'",
        3,
    ),
    (
        "leaf with a child",
        _tree(f'<core.log message="x">{LOG}</core.log>'),
        None,
        None,
        r"<core\.log>: the leaf core\.log has 1 children",
        3,
    ),
    (
        "undeclared port",
        _tree('<core.log mesage="x"/>', model='<Action ID="core.log"><input_port name="message"/></Action>'),
        None,
        None,
        r"port 'mesage' is not declared in the TreeNodesModel of core\.log \(declared: message\)",
        3,
    ),
    (
        "missing port",
        _tree("<core.log/>", model='<Action ID="core.log"><input_port name="message"/></Action>'),
        None,
        None,
        r"<core\.log>: missing port 'message' \(the model declares no default\)",
        3,
    ),
    (
        "missing parameter",
        _tree('<core.log name="say"/>'),
        None,
        None,
        r"gate\.xml:3: behavior_trees\.gate\.params: behaviour 'core\.log' needs parameter 'message'",
        3,
    ),
    (
        "wrong type",
        _tree('<core.wait ticks="many"/>'),
        None,
        None,
        r"gate\.xml:3: behavior_trees\.gate\.params\.ticks: must be int, got str 'many'",
        3,
    ),
    (
        "typed port",
        _tree(
            '<core.wait ticks="2.5"/>', model='<Action ID="core.wait"><input_port name="ticks" type="int"/></Action>'
        ),
        None,
        None,
        r"<core\.wait>: port 'ticks': '2\.5' is not a number \(int\)",
        3,
    ),
    (
        "remapped port",
        _tree('<rami.survey potential_buoys="{buoys}"/>'),
        None,
        None,
        r"port 'potential_buoys' is remapped to '\{buoys\}'",
        3,
    ),
    (
        "unknown memory field",
        _tree('<rami.survey depth="{depth}"/>'),
        None,
        None,
        r"port 'depth': unknown memory field 'depth'",
        3,
    ),
    (
        "custom control",
        _tree(f"<Switcher>{LOG}</Switcher>", model='<Control ID="Switcher"/>'),
        None,
        None,
        r"<Switcher>: the custom control Switcher has no mmframework implementation",
        3,
    ),
    (
        "outside the folder",
        None,
        {"btcpp": "../gate.xml", "id": "Gate"},
        None,
        r"behavior_trees\.gate\.btcpp: '\.\./gate\.xml' resolves outside",
        None,
    ),
    (
        "absolute path",
        None,
        {"btcpp": "/etc/hostname", "id": "Gate"},
        None,
        r"behavior_trees\.gate\.btcpp: absolute path '/etc/hostname' refused",
        None,
    ),
    ("missing file", None, {"btcpp": "nowhere.xml"}, None, r"nowhere\.xml: file not found", None),
    (
        "unknown entry key",
        None,
        {"btcpp": "gate.xml", "tree": "Gate"},
        None,
        r"behavior_trees\.gate\.tree: unknown key 'tree' of a BT\.CPP subtree \(known: btcpp, id\)",
        None,
    ),
    (
        "several trees, no id",
        _tree(LOG, trees=f'  <BehaviorTree ID="Other">{LOG}</BehaviorTree>\n'),
        {"btcpp": "gate.xml"},
        None,
        r"holds several BehaviorTrees: name one with id \(known: Gate, Other\)",
        None,
    ),
    (
        "include",
        '<root BTCPP_format="4"><include path="other.xml"/></root>',
        None,
        None,
        r"<include> is not supported",
        1,
    ),
    (
        "generic node without ID",
        _tree('<Action name="x"/>'),
        None,
        None,
        r"<Action name=\"x\">: <Action> needs an ID",
        3,
    ),
    (
        "bad JSON",
        _tree('<core.set_memory field="ring" value="json:[1,"/>'),
        None,
        None,
        r"port 'value': bad JSON after 'json:'",
        3,
    ),
]


@pytest.mark.parametrize(
    ("xml", "entry", "extra", "expected", "line"), [c[1:] for c in MALFORMED], ids=[c[0] for c in MALFORMED]
)
def test_a_bad_btcpp_tree_is_one_line_from_mmf_validate(
    xml: str | None,
    entry: dict[str, object] | None,
    extra: dict[str, object] | None,
    expected: str,
    line: int | None,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    spec = _write_case(tmp_path, xml if xml is not None else _tree(LOG), entry=entry, extra=extra)
    assert main(["validate", str(spec)]) == 1
    captured = capsys.readouterr()
    err = captured.err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in captured.err + captured.out, err
    assert re.search(expected, err), err
    if line is not None:
        assert f"gate.xml:{line}:" in err


def test_every_malformed_case_says_something_of_its_own() -> None:
    assert len(MALFORMED) >= 20
    assert len({c[4] for c in MALFORMED}) == len(MALFORMED)


def test_load_spec_raises_the_same_error(tmp_path: Path) -> None:
    _write_case(tmp_path, _tree("<Delay>" + LOG + "</Delay>"))
    with pytest.raises(SpecError, match=r"gate\.xml:3: <Delay>: BT\.CPP's Delay has no mmframework equivalent"):
        load_spec(tmp_path / "vehicle.yaml")
