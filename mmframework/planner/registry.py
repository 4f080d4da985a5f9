"""Backend lookup by name; imports the heavy backend modules only on demand."""

from __future__ import annotations

import importlib
import json
from pathlib import Path

from mmframework.planner.backend import ModelBackend, PlannerModel

DEFAULT_BACKEND = "minilm-seq2seq"
_BACKENDS = {
    "minilm-seq2seq": ("mmframework.planner.minilm_seq2seq", "MiniLMSeq2SeqBackend"),
    "hf-seq2seq": ("mmframework.planner.hf_seq2seq", "HfSeq2SeqBackend"),
}
BACKEND_NAMES: tuple[str, ...] = tuple(_BACKENDS)


def get_backend(name: str = DEFAULT_BACKEND) -> ModelBackend:
    """A backend instance with default options.

    Args:
        name: ``"minilm-seq2seq"`` (default) or ``"hf-seq2seq"``.

    Raises:
        ValueError: For an unknown name.
    """
    if name not in _BACKENDS:
        raise ValueError(f"unknown planner backend {name!r} (known: {', '.join(_BACKENDS)})")
    module, cls = _BACKENDS[name]
    backend: ModelBackend = getattr(importlib.import_module(module), cls)()
    return backend


def load_model(directory: Path) -> PlannerModel:
    """Load a saved planner with the backend recorded in its ``planner.json``.

    Raises:
        FileNotFoundError: If ``planner.json`` is missing.
    """
    config = json.loads((Path(directory) / "planner.json").read_text())
    return get_backend(str(config["backend"])).load(Path(directory))
