"""The plugin host: discovery in a fixed order, and a typed facade with one method per hook.

Discovery order: built-ins, entry points in group ``mmframework``, then entry points in group
``mmframework.vehicles`` (YAML-only vehicles: each names the package that holds its ``vehicle.yaml`` as data),
then a local plugins dir (``--plugins-dir`` / ``MMF_PLUGINS_DIR``), then ``check_pending()``. A plugin that
fails to import is recorded by name in ``failures`` and does not stop the others. There is no global host: ``make_host``
builds a fresh one, so tests never share state.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING, Any, TypeVar

import pluggy

from mmframework import hookimpl, hookspecs
from mmframework.errors import MmfError, PluginError

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.manager_events import ManagerEvent
    from mmframework.memory import MissionMemory
    from mmframework.scene import Scene
    from mmframework.spec.models import Operation, VehicleSpec
    from mmframework.world import World

ENTRY_POINT_GROUP = "mmframework"
VEHICLES_ENTRY_POINT_GROUP = "mmframework.vehicles"
"""Entry points of YAML-only vehicles: ``name = "package"``, the package holding ``vehicle.yaml`` as data."""
SPEC_FILE = "vehicle.yaml"
BUILTIN_MODULES = ("mmframework.builtins",)
T = TypeVar("T")


@dataclass(frozen=True)
class PluginFailure:
    """A plugin that could not be loaded."""

    name: str
    error: str


@dataclass
class Registry:
    """Names contributed by plugins to one contribution hook, with the plugin that gave each."""

    kind: str
    items: dict[str, Any] = field(default_factory=dict)
    owners: dict[str, str] = field(default_factory=dict)

    def add(self, owner: str, name: str, value: Any) -> None:
        if name in self.items:
            msg = f"{self.kind} {name!r} is registered by both {self.owners[name]!r} and {owner!r}"
            raise PluginError(msg)
        self.items[name] = value
        self.owners[name] = owner

    def get(self, name: str) -> Any:
        try:
            return self.items[name]
        except KeyError:
            known = ", ".join(sorted(self.items)) or "none"
            raise MmfError(f"unknown {self.kind} {name!r} (known: {known})") from None


class DataVehicle:
    """A vehicle that is package data only (``mmf new-vehicle NAME --ros-link``): it registers its spec, no code.

    Args:
        name: the vehicle name (the entry point's or the folder's).
        spec: its ``vehicle.yaml``.
    """

    def __init__(self, name: str, spec: Path) -> None:
        self.name = name
        self.spec = spec

    @hookimpl
    def mmf_register_vehicles(self, register: hookspecs.RegisterVehicle) -> None:
        register(self.name, self.spec)


def _data_package_spec(package: str) -> Path:
    """The ``vehicle.yaml`` of an installed data-only package (a namespace package: nothing is imported)."""
    found = importlib.util.find_spec(package)
    folders = list(found.submodule_search_locations or []) if found is not None else []
    for folder in folders:
        if (Path(folder) / SPEC_FILE).is_file():
            return Path(folder) / SPEC_FILE
    raise PluginError(f"package {package!r} holds no {SPEC_FILE} (looked in: {', '.join(folders) or 'nowhere'})")


class PluginHost:
    """A typed facade over a pluggy manager."""

    def __init__(self) -> None:
        self.pm = pluggy.PluginManager("mmframework")
        self.pm.add_hookspecs(hookspecs)
        self.failures: list[PluginFailure] = []
        self._registries: dict[str, Registry] = {}
        self._versions: dict[str, str] = {}
        # (id of the spec, name it was looked up by) -> its checked catalogue entry
        self._catalogue: dict[tuple[int, str | None], Vehicle] = {}
        self._callers: dict[tuple[str, str | None], Any] = {}

    # ------------------------------------------------------------------ discovery

    def load(self, plugins_dir: Path | None = None, *, entry_points: bool = True) -> PluginHost:
        """Discover plugins in the documented order and check every hookimpl names a real hook."""
        for module in BUILTIN_MODULES:
            self.pm.register(importlib.import_module(module), name=module.rsplit(".", 1)[-1])
        if entry_points:
            self._load_entry_points()
            self._load_data_vehicles()
        folder = plugins_dir or (Path(os.environ["MMF_PLUGINS_DIR"]) if os.environ.get("MMF_PLUGINS_DIR") else None)
        if folder is not None:
            self._load_dir(folder)
        try:
            self.pm.check_pending()
        except pluggy.PluginValidationError as exc:
            raise PluginError(str(exc)) from None
        return self

    def _load_entry_points(self) -> None:
        seen: set[str] = set()
        for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
            # The same distribution can appear twice through symlinked site-packages paths.
            if ep.name in seen:
                continue
            seen.add(ep.name)
            try:
                plugin = ep.load()
            except Exception as exc:  # noqa: BLE001 - a broken plugin must not take down the CLI
                self.failures.append(PluginFailure(ep.name, f"{type(exc).__name__}: {exc}"))
                continue
            self._register(plugin, ep.name)
            if ep.dist is not None:
                self._versions[ep.name] = ep.dist.version

    def _load_data_vehicles(self) -> None:
        seen: set[str] = set()
        for ep in importlib.metadata.entry_points(group=VEHICLES_ENTRY_POINT_GROUP):
            if ep.name in seen:
                continue
            seen.add(ep.name)
            try:
                spec = _data_package_spec(ep.module)
            except (PluginError, ImportError, ValueError) as exc:
                self.failures.append(PluginFailure(ep.name, f"{type(exc).__name__}: {exc}"))
                continue
            self._register(DataVehicle(ep.name, spec), ep.name)
            if ep.dist is not None:
                self._versions[ep.name] = ep.dist.version

    def _load_dir(self, folder: Path) -> None:
        if not folder.is_dir():
            raise PluginError(f"plugins dir not found: {folder}")
        for path in sorted(folder.iterdir()):
            if path.name.startswith((".", "_")):
                continue
            if path.suffix == ".py":
                self._load_file(path.stem, path)
            elif (path / "__init__.py").is_file():
                self._load_file(path.name, path / "__init__.py", package_dir=path)
            elif (path / "src").is_dir():
                # A scaffolded plugin project: load its package from src/ (a YAML-only one registers its spec).
                for pkg in sorted((path / "src").iterdir()):
                    if (pkg / "__init__.py").is_file():
                        self._load_file(pkg.name, pkg / "__init__.py", package_dir=pkg)
                    elif (pkg / SPEC_FILE).is_file():
                        self._register(DataVehicle(pkg.name, pkg / SPEC_FILE), pkg.name)

    def _load_file(self, name: str, file: Path, package_dir: Path | None = None) -> None:
        if self.pm.get_plugin(name) is not None or (name in sys.modules and _same_file(sys.modules[name], file)):
            module = sys.modules.get(name)
            if module is not None and self.pm.is_registered(module):
                return
        try:
            spec = importlib.util.spec_from_file_location(
                name, file, submodule_search_locations=[str(package_dir)] if package_dir else None
            )
            if spec is None or spec.loader is None:
                raise ImportError(f"cannot import {file}")
            module = importlib.util.module_from_spec(spec)
            sys.modules[name] = module
            spec.loader.exec_module(module)
        except Exception as exc:  # noqa: BLE001 - reported by name, the others still load
            sys.modules.pop(name, None)
            self.failures.append(PluginFailure(name, f"{type(exc).__name__}: {exc}"))
            return
        self._register(module, name)

    def _register(self, plugin: object, name: str) -> None:
        if self.pm.get_plugin(name) is not None or self.pm.is_registered(plugin):
            return
        try:
            self.pm.register(plugin, name=name)
        except ValueError as exc:
            self.failures.append(PluginFailure(name, str(exc)))

    # ------------------------------------------------------------------ introspection

    def plugin_names(self) -> list[str]:
        """Names of the registered plugins, built-ins first."""
        return [name for name, _ in self.pm.list_name_plugin()]

    def hooks_of(self, name: str) -> list[str]:
        """Hook names a registered plugin implements."""
        plugin = self.pm.get_plugin(name)
        return sorted(h.name for h in self.pm.get_hookcallers(plugin) or [])

    def version_of(self, name: str) -> str:
        """The distribution version of a plugin, or '-' when it has none (built-ins, local files)."""
        if name == "builtins":
            from mmframework import __version__

            return __version__
        return self._versions.get(name, "-")

    # ------------------------------------------------------------------ contribution hooks

    def _collect(self, kind: str, hook: str) -> Registry:
        if kind in self._registries:
            return self._registries[kind]
        registry = Registry(kind)
        caller = getattr(self.pm.hook, hook)
        for impl in caller.get_hookimpls():
            owner = self.pm.get_name(impl.plugin) or "?"
            impl.function(register=lambda n, v, _o=owner: registry.add(_o, n, v))
        self._registries[kind] = registry
        return registry

    def vehicles(self) -> Registry:
        """Vehicle name to spec path."""
        return self._collect("vehicle", "mmf_register_vehicles")

    def behaviours(self) -> Registry:
        """Behaviour name to leaf factory."""
        return self._collect("behaviour", "mmf_register_behaviours")

    def model_backends(self) -> Registry:
        """Backend name to backend factory."""
        return self._collect("model backend", "mmf_register_model_backends")

    def paraphrasers(self) -> Registry:
        """Paraphraser name to factory."""
        return self._collect("paraphraser", "mmf_register_paraphrasers")

    # ------------------------------------------------------------------ other hooks

    def ingest_logs(self, path: Path, vehicle: str | None) -> Any:
        """An ``IngestResult`` from the first plugin that reads ``path``: the owner of ``vehicle``'s hooks only."""
        return self._caller("mmf_ingest_logs", self._owner_of_name(vehicle))(path=path, vehicle=vehicle)

    def observe_manager_event(self, event: ManagerEvent) -> None:
        """Tell every plugin about a manager step."""
        self.pm.hook.mmf_observe_manager_event(event=event)

    def run_experiment(
        self, vehicle: str, out: Path, quick: bool, sessions: int | None = None, adapter: Path | None = None
    ) -> Path | None:
        """Run a vehicle's experiment harness (its plugin's hook); None when it has none."""
        result: Path | None = self._caller("mmf_run_experiment", self._owner_of_name(vehicle))(
            vehicle=vehicle, out=out, quick=quick, sessions=sessions, adapter=adapter
        )
        return result

    # ------------------------------------------------------------------ per-vehicle dispatch

    def _vehicle_plugins(self) -> set[str]:
        """Names of the plugins that register at least one vehicle."""
        return set(self.vehicles().owners.values())

    def _owner_of_name(self, vehicle: str | None) -> str | None:
        """The plugin that registered the vehicle ``vehicle``, or None (no name, or no plugin holds it)."""
        return self.vehicles().owners.get(vehicle) if vehicle is not None else None

    def _caller(self, hook: str, owner: str | None) -> Any:
        """``hook`` called on ``owner`` only; with no owner, on the plugins that register no vehicle.

        A vehicle plugin thus never sees another vehicle's calls and compares no names (pluggy's
        ``subset_hook_caller``, as pytest calls per-item hooks on their own plugins).
        """
        key = (hook, owner)
        cached = self._callers.get(key)
        if cached is None:
            others = self._vehicle_plugins() - ({owner} if owner is not None else set())
            removed = [p for name, p in self.pm.list_name_plugin() if name in others]
            cached = self._callers[key] = self.pm.subset_hook_caller(hook, remove_plugins=removed)
        return cached

    def hooks_for(self, owner: str | None) -> OwnerHooks:
        """The per-vehicle hooks of a vehicle that ``owner`` registered (None: a spec no plugin registered)."""
        return OwnerHooks(self, owner)

    # ------------------------------------------------------------------ vehicles

    def spec_path(self, name_or_path: str) -> Path:
        """The spec file of a registered vehicle, or the path itself when it is a file."""
        candidate = Path(name_or_path)
        if candidate.suffix in {".yaml", ".yml"} or candidate.is_file():
            return candidate
        path: Path = self.vehicles().get(name_or_path)
        return path

    def vehicle(self, name_or_path: str) -> Vehicle:
        """Load and check a vehicle by vehicle name or spec file: the catalogue entry every caller reads.

        Besides the spec's own checks, its templates render and every name it gives the plugins resolves
        (``catalogue.checks``). The owner is the plugin that registered the name; a spec given as a file
        belongs to the plugin that registered a vehicle of its ``vehicle.name`` (a variant of that vehicle,
        sharing its models), else to none: then its per-vehicle hooks go to the plugins that register no vehicle.
        """
        from mmframework.catalogue import Vehicle
        from mmframework.catalogue.checks import check_vehicle
        from mmframework.spec import load_spec

        path = self.spec_path(name_or_path)
        spec = load_spec(path)
        registered_as = None if Path(path) == Path(name_or_path) else name_or_path
        key = (id(spec), registered_as)
        cached = self._catalogue.get(key)
        # Specs are cached frozen objects: check each one once per host (the checks call plugin hooks).
        if cached is not None and cached.spec is spec:
            return cached
        vehicles = self.vehicles()
        owner = vehicles.owners.get(registered_as or spec.vehicle.name)
        vehicle = Vehicle(
            spec,
            path=Path(path),
            owner=owner,
            behaviours=self.behaviours().items,
            model_backends=self.model_backends().items,
            paraphrasers=self.paraphrasers().items,
            hooks=self.hooks_for(owner),
        )
        check_vehicle(vehicle, vehicles, registered_as=registered_as)
        self._catalogue[key] = vehicle
        return vehicle

    def vehicle_for(self, spec: VehicleSpec) -> Vehicle:
        """The catalogue entry of a spec already loaded and changed (training overrides, a refit): unchecked.

        Its owner is the plugin that registered a vehicle of its ``vehicle.name``, as for a spec file.
        """
        from mmframework.catalogue import Vehicle

        owner = self.vehicles().owners.get(spec.vehicle.name)
        return Vehicle(
            spec,
            owner=owner,
            behaviours=self.behaviours().items,
            model_backends=self.model_backends().items,
            paraphrasers=self.paraphrasers().items,
            hooks=self.hooks_for(owner),
        )

    def load_vehicle(self, name_or_path: str) -> VehicleSpec:
        """The checked spec of ``vehicle(name_or_path)``, for callers that need the spec alone."""
        return self.vehicle(name_or_path).spec


class OwnerHooks:
    """The per-vehicle hooks of one vehicle, called on the plugin that registered it (``catalogue.VehicleHooks``).

    Args:
        host: the loaded host.
        owner: the plugin that registered the vehicle; None for a spec no plugin registered.
    """

    def __init__(self, host: PluginHost, owner: str | None) -> None:
        self._host = host
        self._owner = owner

    def _call(self, hook: str, **kwargs: Any) -> Any:
        return self._host._caller(hook, self._owner)(**kwargs)

    def extra_operations(self, spec: VehicleSpec) -> list[Operation]:
        """Operations the plugins supply now, in plugin order."""
        results: list[list[Operation] | None] = self._call("mmf_extra_operations", spec=spec)
        return [op for ops in reversed(results) if ops for op in ops]

    def render_memory_context(self, spec: VehicleSpec, memory: MissionMemory, command: str) -> list[str] | None:
        """The plugin's context sentences for ``command``, or None to use the keyword filter."""
        result: list[str] | None = self._call("mmf_render_memory_context", spec=spec, memory=memory, command=command)
        return result

    def build_extra_examples(self, spec: VehicleSpec, seed: int) -> list[dict[str, Any]]:
        """Extra dataset cases, in plugin order."""
        results: list[list[dict[str, Any]] | None] = self._call("mmf_build_extra_examples", spec=spec, seed=seed)
        return [case for cases in reversed(results) if cases for case in cases]

    def make_world(self, spec: VehicleSpec, scenario: Path | None, seed: int) -> World | None:
        """The vehicle's world or simulator, or None when its plugin makes none."""
        world: World | None = self._call("mmf_make_world", spec=spec, scenario=scenario, seed=seed)
        return world

    def describe_scene(self, spec: VehicleSpec, world: World) -> Scene | None:
        """The world's current scene, or None when the plugin draws none."""
        result: Scene | None = self._call("mmf_describe_scene", spec=spec, world=world)
        return result


def _same_file(module: ModuleType, file: Path) -> bool:
    return getattr(module, "__file__", None) == str(file)


def make_host(plugins_dir: Path | None = None, *, entry_points: bool = True) -> PluginHost:
    """A fresh, loaded plugin host."""
    return PluginHost().load(plugins_dir, entry_points=entry_points)


__all__ = ["ENTRY_POINT_GROUP", "OwnerHooks", "PluginFailure", "PluginHost", "Registry", "make_host"]
