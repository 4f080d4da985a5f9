"""`mmf` gives numpy's OpenBLAS one thread (``cli.keep_cores_for_torch``), so no spinning BLAS worker takes a core
from the planner's torch threads."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from mmframework.cli import BLAS_THREADS, keep_cores_for_torch

THREADS_BEFORE_AND_AFTER_NUMPY = """
import os, sys
{prelude}
assert "numpy" not in sys.modules, "numpy was loaded before the count"
before = len(os.listdir("/proc/self/task"))
import numpy
print(len(os.listdir("/proc/self/task")) - before)
"""
COUNTS_THREADS = Path("/proc/self/task").is_dir() and len(os.sched_getaffinity(0)) >= 2


def _new_threads(prelude: str, env: dict[str, str]) -> int:
    """Threads numpy's import starts in a fresh interpreter after ``prelude``."""
    code = THREADS_BEFORE_AND_AFTER_NUMPY.format(prelude=prelude)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=False)
    assert done.returncode == 0, done.stderr
    return int(done.stdout.strip().splitlines()[-1])


def _environment() -> dict[str, str]:
    """This environment without the variables OpenBLAS takes its thread count from."""
    ignored = (BLAS_THREADS, "OMP_NUM_THREADS", "GOTO_NUM_THREADS")
    return {k: v for k, v in os.environ.items() if k not in ignored}


def test_importing_the_command_line_loads_no_numpy() -> None:
    # The default only works if numpy (and with it OpenBLAS) is loaded after `main` starts.
    code = "import sys, mmframework.cli; print('numpy' in sys.modules)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "False"


@pytest.mark.skipif(not COUNTS_THREADS, reason="needs /proc and 2 usable CPUs (OpenBLAS starts no worker on one)")
def test_numpy_starts_no_blas_worker_after_mmf_started() -> None:
    # Without `mmf`, numpy's import starts OpenBLAS workers: the count can see them.
    assert _new_threads("", _environment()) >= 1
    after_main = "from mmframework.cli import main\nmain(['--help'])"
    assert _new_threads(after_main, _environment()) == 0


@pytest.mark.parametrize(("given", "kept"), [(None, "1"), ("", "1"), ("0", "1"), ("2", "2"), ("1", "1")])
def test_an_operators_own_thread_count_is_kept(monkeypatch: pytest.MonkeyPatch, given: str | None, kept: str) -> None:
    if given is None:
        monkeypatch.delenv(BLAS_THREADS, raising=False)
    else:
        monkeypatch.setenv(BLAS_THREADS, given)
    keep_cores_for_torch()
    assert os.environ[BLAS_THREADS] == kept
