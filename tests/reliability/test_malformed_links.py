"""A corpus of malformed link files: `mmf validate` rejects each with one line naming file, line and a hint.

Each ``links/bad_*.yaml`` starts with ``# expect: REGEX``, what its one stderr line must hold; all are checked
against ``links/vehicle.yaml`` and the corpus's own message types (``links/msg``). The good link files beside
them, the bundled Zeno link and the two examples are accepted.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

from mmframework.cli import main

HERE = Path(__file__).resolve().parent
LINKS = HERE / "links"
CORPUS = sorted(LINKS.glob("bad_*.yaml"))
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "tests" / "link"))


@pytest.fixture(autouse=True)
def _ros_definitions() -> None:
    from ros_graph import require_ros

    require_ros()  # the field checks read the message definitions with genmsg


def test_the_corpus_has_at_least_25_link_files() -> None:
    assert len(CORPUS) >= 25


@pytest.mark.parametrize("path", CORPUS, ids=[p.stem for p in CORPUS])
def test_each_malformed_link_is_one_error_line(path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    expected = path.read_text().splitlines()[0].removeprefix("# expect: ")
    code = main(["validate", str(LINKS / "vehicle.yaml"), "--link", str(path)])
    err = capsys.readouterr().err
    assert code == 1, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    assert re.search(expected, lines[0]), lines[0]
    assert re.search(r"\.yaml(:\d+)?: ", lines[0]) and "(hint: " in lines[0], lines[0]


@pytest.mark.parametrize(
    "target",
    [
        ["tests/reliability/links/vehicle.yaml", "--link", "tests/reliability/links/good_topic.yaml"],
        ["tests/reliability/links/vehicle.yaml", "--link", "tests/reliability/links/good_action.yaml"],
        ["zeno_ros"],
        ["examples/ros_links/actionlib_auv/vehicle.yaml"],
        ["examples/ros_links/string_glider/vehicle.yaml"],
    ],
)
def test_good_links_are_accepted(
    target: list[str], capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(ROOT)
    code = main(["validate", *target])
    out, err = capsys.readouterr()
    assert code == 0, err
    link_line = out.strip().splitlines()[-1]
    assert "ros_link.yaml: ok (" in link_line or "good_" in link_line, out
    assert ("topics: starts" in link_line) != ("actionlib: " in link_line)


def test_validate_checks_the_link_without_loading_rospy() -> None:
    import subprocess

    code = (
        "import sys; from mmframework.cli import main; code = main(['validate', 'zeno_ros']); "
        "print('rospy' in sys.modules, 'genpy.dynamic' in sys.modules, code)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT).stdout
    assert out.strip().splitlines()[-1] == "False False 0", out
