"""The model store: where a vehicle's trained planner lives in the cache, and loading it.

A trained model lives in ``<cache root>/<vehicle>-<hash12>/`` where the hash covers what trains it: the
spec's training inputs (``spec.training_inputs``: the dataset templates, operations, memory, prompts and
model settings, not the behavior trees or the manager's settings) and the dataset (``dataset_hash``), so
editing either trains a new model and an unchanged pair is never trained twice. The cache root is ``$MMF_CACHE_DIR`` or
``~/.cache/mmframework/adapters``. ``metadata.json`` is written last: a folder without it is an
interrupted run, never mistaken for a trained model.

Both pipelines stand on this module: training writes the store (``mmframework.training``), the
manager and evaluation read it. Torch is imported only by the backend, when ``load_planner`` runs it.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mmframework.errors import MmfError
from mmframework.fileio import read_input_text
from mmframework.planner.backend import ModelBackend, PlannerModel
from mmframework.planner.errors import ModelNotFoundError
from mmframework.spec.training_inputs import training_inputs

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.spec.models import VehicleSpec

METADATA_FILE = "metadata.json"
CACHE_ENV = "MMF_CACHE_DIR"


def spec_hash(spec: VehicleSpec) -> str:
    """sha256 of the canonical JSON (sorted keys, no spaces) of what trains the model (``training_inputs``).

    Behavior trees, the manager's and the confidence settings and the data files' locations are marked
    untrained in ``spec.models``: editing them keeps the model.
    """
    text = json.dumps(training_inputs(spec), sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def cache_root() -> Path:
    """``$MMF_CACHE_DIR`` or ``~/.cache/mmframework/adapters``."""
    env = os.environ.get(CACHE_ENV)
    return Path(env).expanduser() if env else Path.home() / ".cache" / "mmframework" / "adapters"


def adapter_dir(spec: VehicleSpec, data_hash: str, root: Path | None = None) -> Path:
    """``<root>/<vehicle>-<hash12>``, the hash covering the spec hash and the dataset hash."""
    key = hashlib.sha256(f"{spec_hash(spec)}:{data_hash}".encode()).hexdigest()[:12]
    return (root or cache_root()) / f"{spec.vehicle.name}-{key}"


def read_metadata(directory: Path) -> dict[str, Any] | None:
    """The ``metadata.json`` of an adapter folder, or None when absent or unreadable."""
    try:
        data = json.loads(read_input_text(directory / METADATA_FILE, "model metadata"))
    except (MmfError, json.JSONDecodeError, RecursionError):
        return None
    return data if isinstance(data, dict) else None


def find_adapter(spec: VehicleSpec, root: Path | None = None) -> Path | None:
    """The newest trained model of this exact spec, else the newest trained from it with overrides."""
    folder = root or cache_root()
    if not folder.is_dir():
        return None
    wanted = spec_hash(spec)
    exact: list[tuple[float, Path]] = []
    derived: list[tuple[float, Path]] = []
    for candidate in folder.glob(f"{spec.vehicle.name}-*"):
        meta = read_metadata(candidate)
        if meta is None or meta.get("vehicle") != spec.vehicle.name:
            continue
        created = float(meta.get("created", 0.0))
        if meta.get("spec_hash") == wanted:
            exact.append((created, candidate))
        elif meta.get("source_spec_hash") == wanted:
            derived.append((created, candidate))
    for found in (exact, derived):
        if found:
            return max(found)[1]
    return None


def load_planner(vehicle: Vehicle, *, adapter: Path | None = None, root: Path | None = None) -> PlannerModel:
    """Load the trained planner of the vehicle's spec (or the model folder ``adapter``) with its model backend.

    Raises:
        MmfError: When no trained model matches: ``run `mmf train VEHICLE```.
    """
    spec = vehicle.spec
    if adapter is not None and read_metadata(adapter) is None:
        # MMF_CACHE_DIR is beside the point here: the folder given is not a model folder.
        if not adapter.exists():
            state = "does not exist"
        elif not adapter.is_dir():
            state = "is not a folder"
        else:
            state = f"holds no {METADATA_FILE}, so it is no finished model folder"
        cached = find_adapter(spec, root)
        hint = f"e.g. {cached}" if cached is not None else f"run `mmf train {spec.vehicle.name}` to make one"
        msg = f"--adapter {adapter}: {state}; give a folder `mmf train` wrote (it prints 'model folder: ...'; {hint})"
        raise MmfError(msg)
    directory = adapter or find_adapter(spec, root)
    meta = read_metadata(directory) if directory is not None else None
    if directory is None or meta is None:
        where = adapter if adapter is not None else root or cache_root()
        msg = (
            f"no trained model for {spec.vehicle.name!r} in {where}: run `mmf train {spec.vehicle.name}` "
            f"(or set {CACHE_ENV})"
        )
        raise MmfError(msg)
    backend_name = str(meta.get("backend", spec.model.backend))
    backend: ModelBackend = vehicle.model_backend(backend_name)()
    try:
        return backend.load(directory)
    except MmfError:
        raise
    except (ModelNotFoundError, OSError, KeyError, ValueError, RuntimeError) as exc:
        msg = f"cannot load the model in {directory}: {type(exc).__name__}: {exc}"
        raise MmfError(msg) from None


__all__ = [
    "CACHE_ENV",
    "METADATA_FILE",
    "adapter_dir",
    "cache_root",
    "find_adapter",
    "load_planner",
    "read_metadata",
    "spec_hash",
]
