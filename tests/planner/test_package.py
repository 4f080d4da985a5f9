"""Package-level guarantees: cheap import, both built-in backends registered."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from mmframework.planner import ModelBackend
from mmframework.plugins import make_host


def test_importing_planner_and_backend_does_not_import_torch() -> None:
    code = "import sys, mmframework.planner, mmframework.planner.backend; print('torch' in sys.modules)"
    out = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        check=True,
        cwd=Path(__file__).resolve().parents[2],
    )
    assert out.stdout.strip() == "False"


def test_the_builtin_plugin_registers_both_backends() -> None:
    pytest.importorskip("torch")
    backends = make_host().model_backends()
    assert {"minilm-seq2seq", "hf-seq2seq"} <= set(backends.items)
    for name in ("minilm-seq2seq", "hf-seq2seq"):
        backend = backends.get(name)()
        assert isinstance(backend, ModelBackend) and backend.name == name
