"""The example plugin's own tests pass (they sit outside the testpaths, as a plugin project's tests would)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "hull_inspector"


def test_hull_inspector_plugin_tests_pass() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-W", "error", str(EXAMPLE / "tests")],
        capture_output=True,
        text=True,
        cwd=EXAMPLE,
        check=False,
    )
    assert result.returncode == 0, result.stdout + result.stderr
