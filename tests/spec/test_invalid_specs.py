"""Every invalid spec gives one readable line naming file, line and field, exit code 1, no traceback."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from mmframework.cli import main
from mmframework.errors import SpecError
from mmframework.plugins import PluginHost, make_host

INVALID = sorted((Path(__file__).parent / "invalid").glob("*.yaml"))


def _expected(path: Path) -> str:
    first = path.read_text(encoding="utf-8").splitlines()[0]
    assert first.startswith("# expect: ")
    return first.removeprefix("# expect: ")


def test_there_are_at_least_twenty_invalid_specs() -> None:
    assert len(INVALID) >= 20


@pytest.fixture(scope="module")
def host() -> PluginHost:
    return make_host()


@pytest.mark.parametrize("path", INVALID, ids=[p.stem for p in INVALID])
def test_invalid_spec_raises_spec_error(path: Path, host: PluginHost) -> None:
    # Through the host, as `mmf validate`: the spec's own checks, then its templates and plugin names.
    with pytest.raises(SpecError, match=_expected(path)) as info:
        host.load_vehicle(str(path))
    assert path.name in str(info.value)


@pytest.mark.parametrize("path", INVALID, ids=[p.stem for p in INVALID])
def test_invalid_spec_cli_prints_one_line(path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["validate", str(path)])
    out, err = capsys.readouterr()
    assert code == 1
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err
    assert re.search(_expected(path), lines[0])


def test_traceback_flag_shows_the_exception(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SpecError):
        main(["--traceback", "validate", str(INVALID[0])])
