"""The basic commands: --help speed and laziness, validate, schema, exit codes."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from mmframework.cli import main

ROOT = Path(__file__).resolve().parents[2]


def test_help_does_not_import_torch() -> None:
    code = "import sys; from mmframework.cli import main; main(['--help']); print('torch' in sys.modules)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip().endswith("False")
    assert "Commands" in result.stdout


def test_validate_does_not_import_torch() -> None:
    code = (
        "import sys; from mmframework.cli import main; rc = main(['validate', 'rami_poc']); "
        "print(rc, 'torch' in sys.modules)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip().splitlines()[-1] == "0 False"


@pytest.mark.parametrize("vehicle", ["rami_poc", "zeno_ros"])
def test_validate_bundled_vehicles(vehicle: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["validate", vehicle]) == 0
    assert ": ok (" in capsys.readouterr().out


def test_validate_by_plugin_name_and_unknown_target(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["validate", "no_such_thing"]) == 1
    err = capsys.readouterr().err
    assert err.startswith("error: 'no_such_thing' is neither a spec file nor a vehicle or plugin")


def test_schema_check_detects_a_stale_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "vehicle.schema.json"
    assert main(["schema", "--out", str(out)]) == 0
    assert main(["schema", "--out", str(out), "--check"]) == 0
    out.write_text("{}\n", encoding="utf-8")
    assert main(["schema", "--out", str(out), "--check"]) == 1
    assert "stale" in capsys.readouterr().err


def test_every_command_has_help(capsys: pytest.CaptureFixture[str]) -> None:
    import typer.main

    from mmframework.cli.app import app

    group = typer.main.get_command(app)
    for name in group.commands:  # type: ignore[attr-defined]
        assert main([name, "--help"]) == 0, name
    assert "Usage" in capsys.readouterr().out


def test_usage_error_exits_non_zero(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["validate"]) == 2
    assert "Missing argument" in capsys.readouterr().err
