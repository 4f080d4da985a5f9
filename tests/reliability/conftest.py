"""Helpers for the reliability tests: run the CLI in-process and check that nothing else changed."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

from mmframework.cli import main

FIXTURE_BAGS = Path(__file__).resolve().parents[2].parent / "shared" / "fixtures" / "bags"
TOY_SPEC = Path(__file__).resolve().parents[1] / "confidence" / "toy_vehicle.yaml"

TOY_PLUGIN = f"""
from pathlib import Path

import mmframework
from mmframework.testing.lookup import LookupBackend


@mmframework.hookimpl
def mmf_register_vehicles(register):
    register("toy_gate", Path({str(TOY_SPEC)!r}))


@mmframework.hookimpl
def mmf_register_model_backends(register):
    register("lookup", LookupBackend)
"""


@dataclass(frozen=True)
class CliResult:
    """Exit code and output of one in-process `mmf` call."""

    code: int
    out: str
    err: str


def run_cli(capsys: pytest.CaptureFixture[str], *args: str) -> CliResult:
    """Run `mmf ARGS` in this process (any exception escaping main() fails the test by itself)."""
    capsys.readouterr()
    code = main(list(args))
    captured = capsys.readouterr()
    return CliResult(code, captured.out, captured.err)


def snapshot(root: Path) -> dict[str, tuple[int, int, int]]:
    """Every entry under ``root`` (symlinks not followed) with its mode, size and modification time."""
    seen: dict[str, tuple[int, int, int]] = {}
    for folder, dirs, files in os.walk(root, followlinks=False):
        for name in [*dirs, *files]:
            path = Path(folder, name)
            info = path.lstat()
            seen[str(path.relative_to(root))] = (info.st_mode, info.st_size, info.st_mtime_ns)
    return seen


def assert_one_error_line(result: CliResult, *, contains: str = "") -> None:
    """A refused input: exit code 1 (or 2 for a usage error), one line on stderr, no traceback."""
    assert result.code in (1, 2), result
    lines = result.err.strip().splitlines()
    assert len(lines) == 1, result.err[:2000]
    assert "Traceback" not in result.err
    assert len(lines[0]) < 1000, lines[0][:300]
    assert contains in lines[0], lines[0]


def start_paused(args: list[str], env: dict[str, str], marker: Path) -> subprocess.Popen[bytes]:
    """Start `python -m mmframework ARGS`; return once its plugin touched ``marker`` (its pause point)."""
    child = subprocess.Popen(
        [sys.executable, "-m", "mmframework", *args],
        env={**os.environ, **env, "MMF_TEST_PAUSE": str(marker)},
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    deadline = time.monotonic() + 120
    while not marker.exists() and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    if not marker.exists():
        child.kill()
        _, err = child.communicate()
        pytest.fail(f"the child never reached its pause point: {err.decode()[-2000:]}")
    return child


def kill_child(child: subprocess.Popen[bytes]) -> None:
    """SIGKILL: no handler, no cleanup; the kernel drops the child's flocks."""
    os.kill(child.pid, signal.SIGKILL)
    child.wait(timeout=30)
    assert child.stderr is not None
    child.stderr.close()


@pytest.fixture(scope="module")
def toy_model(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, str]]:
    """A plugins dir with the toy vehicle and a trained (torch-free) lookup model in a private cache: the
    environment variables that make `mmf` see them."""
    root = tmp_path_factory.mktemp("toy")
    (root / "plugins").mkdir()
    (root / "plugins" / "toy_plugin.py").write_text(TOY_PLUGIN, encoding="utf-8")
    env = {"MMF_CACHE_DIR": str(root / "cache"), "MMF_PLUGINS_DIR": str(root / "plugins")}
    with pytest.MonkeyPatch.context() as patch:
        for key, value in env.items():
            patch.setenv(key, value)
        assert main(["train", "toy_gate", "--epochs", "1"]) == 0
    yield env


@pytest.fixture
def fixture_bags() -> Path:
    """The folder of real ROS bags recorded by other projects; skip when absent."""
    if not FIXTURE_BAGS.is_dir():
        pytest.skip(reason=f"fixture bags not found at {FIXTURE_BAGS}")
    return FIXTURE_BAGS
