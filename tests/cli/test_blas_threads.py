"""`mmf` gives numpy's OpenBLAS one thread, so that no spinning BLAS worker takes a core from the planner's torch."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif(not Path("/proc/self/task").is_dir(), reason="counts threads in /proc")

THREADS_BEFORE_AND_AFTER_NUMPY = """
import os
{prelude}
before = len(os.listdir("/proc/self/task"))
import numpy
print(len(os.listdir("/proc/self/task")) - before)
"""


def _new_threads(prelude: str, env: dict[str, str]) -> int:
    code = THREADS_BEFORE_AND_AFTER_NUMPY.format(prelude=prelude)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    return int(done.stdout.strip().splitlines()[-1])


def _environment(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS")}
    return env | extra


def test_importing_the_command_line_loads_no_numpy() -> None:
    # The default only works if numpy (and with it OpenBLAS) is loaded after `main` starts.
    code = "import sys, mmframework.cli; print('numpy' in sys.modules)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "False"


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="OpenBLAS starts no worker thread on one core")
def test_numpy_starts_no_blas_worker_after_mmf_started() -> None:
    # Without `mmf`, numpy's import starts OpenBLAS workers: the count can see them.
    assert _new_threads("", _environment()) >= 1
    after_main = "from mmframework.cli import main\nmain(['--help'])"
    assert _new_threads(after_main, _environment()) == 0


def test_an_operators_own_thread_count_is_kept(monkeypatch: pytest.MonkeyPatch) -> None:
    from mmframework.cli import keep_cores_for_torch

    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "2")
    keep_cores_for_torch()
    assert os.environ["OPENBLAS_NUM_THREADS"] == "2"
    monkeypatch.delenv("OPENBLAS_NUM_THREADS")
    keep_cores_for_torch()
    assert os.environ["OPENBLAS_NUM_THREADS"] == "1"
