"""The package works installed from a wheel, not only as an editable checkout (``-m slow``).

``pip install`` (no dependencies: they are the current environment's) puts the framework and the RAMI plugin
into a folder of their own; ``mmf`` then runs from there, outside the checkout, so every file it reads
(prompt templates, the scaffold) must have come with the wheel.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
JUNK = shutil.ignore_patterns("__pycache__", "*.egg-info", "build", ".*")


def _sources(into: Path) -> tuple[Path, Path]:
    """Copies of the framework's and rami_poc's sources: pip builds in the source tree, which stays clean."""
    framework = into / "mmframework-src"
    framework.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(ROOT / name, framework / name)
    shutil.copytree(ROOT / "mmframework", framework / "mmframework", ignore=JUNK)
    plugin = into / "rami-src"
    shutil.copytree(ROOT / "plugins" / "rami_poc", plugin, ignore=JUNK)
    return framework, plugin


@pytest.mark.slow
def test_pip_install_then_scaffold_validate_and_build_a_dataset(tmp_path: Path) -> None:
    framework, plugin = _sources(tmp_path)
    site = tmp_path / "site"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "install",
            "-q",
            "--no-deps",
            "--no-build-isolation",
            "--disable-pip-version-check",
            "--target",
            str(site),
            str(framework),
            str(plugin),
        ],
        check=True,
        capture_output=True,
        timeout=600,
    )
    assert not (site / "mmframework" / "__editable__").exists()
    work = tmp_path / "work"
    work.mkdir()
    # The installed copies come first on the path, before the checkout's editable install.
    env = {**os.environ, "PYTHONPATH": str(site), "MMF_CACHE_DIR": str(tmp_path / "cache")}
    env.pop("MMF_PLUGINS_DIR", None)

    def mmf(*args: str) -> str:
        result = subprocess.run(
            [sys.executable, "-m", "mmframework", *args], cwd=work, env=env, capture_output=True, text=True
        )
        assert result.returncode == 0, result.stdout + result.stderr
        return result.stdout

    where = subprocess.run(
        [sys.executable, "-c", "import mmframework, rami_poc; print(mmframework.__file__, rami_poc.__file__)"],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    assert all(Path(p).is_relative_to(site) for p in where), where

    mmf("new-vehicle", "reef_scout", "--dir", str(work))
    assert (work / "reef_scout" / "vehicle.schema.json").is_file()
    assert "reef_scout: 3 operations" in mmf("--plugins-dir", str(work), "validate", "reef_scout")
    assert "rami_poc" in mmf("validate", "rami_poc")
    assert "DATASETS GENERATED" in mmf("build-dataset", "rami_poc", "--out", str(work / "dataset"))
    assert (work / "dataset" / "train.jsonl").stat().st_size > 0
    # The data files vehicle.yaml names came with the wheel: its phrasings (above) and its development sets.
    read_dev = (
        "from mmframework.dataset import read_test_file; from mmframework.dataset.devsets import dev_set_file; "
        "from mmframework.plugins import make_host; spec = make_host().load_vehicle('rami_poc'); "
        "path = dev_set_file(spec, 'in_domain'); print(path, len(read_test_file(path, spec)))"
    )
    dev = subprocess.run(
        [sys.executable, "-c", read_dev], cwd=work, env=env, capture_output=True, text=True, check=True
    ).stdout.split()
    assert Path(dev[0]).is_relative_to(site) and int(dev[1]) >= 300, dev
