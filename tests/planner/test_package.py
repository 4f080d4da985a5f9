"""Package-level guarantees: cheap import, registry."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from mmframework.planner import BACKEND_NAMES, ModelBackend, get_backend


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


def test_registry_knows_both_backends() -> None:
    pytest.importorskip("torch")
    assert set(BACKEND_NAMES) == {"minilm-seq2seq", "hf-seq2seq"}
    for name in BACKEND_NAMES:
        backend = get_backend(name)
        assert isinstance(backend, ModelBackend) and backend.name == name
    with pytest.raises(ValueError, match="unknown planner backend"):
        get_backend("nope")
