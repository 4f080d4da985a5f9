"""The model store: where a vehicle's trained planner lives in the cache, and loading it.

A trained model lives in ``<cache root>/<vehicle>-<hash12>/`` where the hash covers the spec
(canonical JSON of its ``model_dump``) and the dataset (``dataset_hash``), so editing either trains
a new model and an unchanged pair is never trained twice. The cache root is ``$MMF_CACHE_DIR`` or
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

if TYPE_CHECKING:
    from mmframework.plugins import PluginHost
    from mmframework.spec.models import VehicleSpec

METADATA_FILE = "metadata.json"
CACHE_ENV = "MMF_CACHE_DIR"


UNTRAINED_SECTIONS = ("confidence",)
"""Spec sections that only shape planning, never the dataset or the model: tuning them keeps the model."""

FILE_SECTIONS = ("data",)
"""Spec sections that say where data is written, not what it is: the loader merges the dataset files into
``dataset``, which is hashed, so moving phrasings between the spec and its data files keeps the model."""


LATER_OPTIONAL_FIELDS = (
    ("dataset", "mirrors"),
    ("dataset", "phrasings"),
    ("dataset", "augmentation"),
    ("model", "training", "refit_with_validation"),
    ("model", "training", "group_by_length"),
)
"""Fields added to the spec later: left empty (or false), they are not hashed, so older models keep their folder."""

LATER_OPTIONAL_PLAN_FIELDS = ("test_examples",)
"""Fields of a ``dataset.plans`` entry added later: left null, they are not hashed."""

RETIRED_FIELDS: dict[tuple[str, ...], Any] = {("model", "generation", "num_beams"): 1}
"""Fields removed from the spec, each with the only value it could take: hashed as if still there, so the
models trained while it existed keep their folder."""


def spec_hash(spec: VehicleSpec) -> str:
    """sha256 of the spec's canonical JSON (sorted keys, no spaces), without the untrained and file sections."""
    data = spec.model_dump(mode="json", exclude={*UNTRAINED_SECTIONS, *FILE_SECTIONS})
    drop_manager_only_fields(data)
    # An empty field added after models were trained must not orphan them.
    for *parents, name in LATER_OPTIONAL_FIELDS:
        section = data
        for key in parents:
            section = section[key]
        if not section[name]:
            del section[name]
    for plan in data["dataset"]["plans"]:
        for name in LATER_OPTIONAL_PLAN_FIELDS:
            if plan.get(name) is None:
                plan.pop(name, None)
    for (*parents, name), value in RETIRED_FIELDS.items():
        section = data
        for key in parents:
            section = section[key]
        section[name] = value
    text = json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def drop_manager_only_fields(data: dict[str, Any]) -> None:
    """Remove fields that only steer the manager's decision from a spec dump, so they never change the hash."""
    for operation in data.get("operations", []):
        operation.pop("confirm", None)
    for name in ("decision", "fit_on"):
        data.get("confidence", {}).pop(name, None)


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


def load_planner(
    spec: VehicleSpec, host: PluginHost, *, adapter: Path | None = None, root: Path | None = None
) -> PlannerModel:
    """Load the trained planner of ``spec`` (or the model folder ``adapter``).

    Raises:
        MmfError: When no trained model matches: ``run `mmf train VEHICLE```.
    """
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
    backend: ModelBackend = host.model_backends().get(backend_name)()
    try:
        return backend.load(directory)
    except MmfError:
        raise
    except (ModelNotFoundError, OSError, KeyError, ValueError, RuntimeError) as exc:
        msg = f"cannot load the model in {directory}: {type(exc).__name__}: {exc}"
        raise MmfError(msg) from None


__all__ = [
    "CACHE_ENV",
    "FILE_SECTIONS",
    "LATER_OPTIONAL_FIELDS",
    "METADATA_FILE",
    "RETIRED_FIELDS",
    "UNTRAINED_SECTIONS",
    "adapter_dir",
    "cache_root",
    "find_adapter",
    "load_planner",
    "read_metadata",
    "spec_hash",
]
