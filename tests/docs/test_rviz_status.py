"""tools/rviz_status.py, the check behind tools/rviz-snapshot.sh: it passes docs/rviz.png and fails a warning.

The warning panel is the Displays panel of the docs/rviz.png this project had before the vehicle side published
``world_ned`` (RViz's Global Status "Warn": no transform for the fixed frame), cut out as the snapshot cuts it.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
TOOL = ROOT / "tools" / "rviz_status.py"
DOCS_STATUS = ROOT / "docs" / "rviz-status.png"
WARNING_PANEL = Path(__file__).parent / "fixtures" / "rviz-status-warning.png"
PANEL = (0, 63, 342, 323)
"""Where tools/rviz-snapshot.sh cuts the Displays panel out of a 1280x800 capture (``-crop 342x260+0+63``)."""


def status(*args: str | Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(TOOL), *map(str, args)], capture_output=True, text=True, check=False)


def test_the_committed_capture_is_ok_and_its_panel_is_cut_from_it() -> None:
    result = status(DOCS_STATUS)
    assert result.returncode == 0 and "Global Status OK" in result.stdout
    cut = np.asarray(Image.open(ROOT / "docs" / "rviz.png").convert("RGB").crop(PANEL))
    assert np.array_equal(cut, np.asarray(Image.open(DOCS_STATUS).convert("RGB")))


def test_a_warning_fails_in_one_line() -> None:
    result = status(WARNING_PANEL)
    assert result.returncode == 1
    assert result.stdout.count("\n") == 1 and "not OK" in result.stdout and "warning pixels" in result.stdout
    assert status("--drawn", WARNING_PANEL).returncode == 0  # drawn, only not OK


def test_a_panel_rviz_has_not_painted_yet_is_not_drawn(tmp_path: Path) -> None:
    grey = tmp_path / "unpainted.png"
    Image.new("RGB", (342, 260), (239, 239, 239)).save(grey)  # the window before its widgets are drawn
    for args in ((grey,), ("--drawn", grey)):
        result = status(*args)
        assert result.returncode == 1 and "not drawn" in result.stdout
