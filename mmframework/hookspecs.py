"""Every hook a plugin can implement. Plugins write ``@mmframework.hookimpl`` on functions of these names.

Each name carries the project prefix ``mmf_`` (pytest's ``pytest_``), so a plugin's own helpers cannot clash
with a hook. Contribution hooks take a ``register`` callback built by the host; it rejects a name that another
plugin already registered, naming both plugins. Per-vehicle hooks (those taking a spec or a vehicle name) are
called on the plugin that registered the vehicle only; a spec no plugin registered gets the hooks of the plugins
that register no vehicle. The host facade (``plugins.PluginHost``) and the vehicle catalogue
(``catalogue.Vehicle``) have one typed method per hook, so callers never touch ``pm.hook``.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pluggy

if TYPE_CHECKING:
    from mmframework.manager_events import ManagerEvent
    from mmframework.memory import MissionMemory
    from mmframework.scene import Scene
    from mmframework.spec.models import Operation, VehicleSpec
    from mmframework.world import World

hookspec = pluggy.HookspecMarker("mmframework")

RegisterVehicle = Callable[[str, Path], None]
RegisterBehaviour = Callable[[str, Callable[..., Any]], None]
RegisterBackend = Callable[[str, Callable[..., Any]], None]
RegisterParaphraser = Callable[[str, Callable[..., Any]], None]


@hookspec
def mmf_register_vehicles(register: RegisterVehicle) -> None:
    """Register vehicle specs: ``register(name, path_to_spec_yaml)``."""


@hookspec
def mmf_register_behaviours(register: RegisterBehaviour) -> None:
    """Register behavior-tree leaves: ``register("rami.survey", factory)``.

    Args:
        register: takes a dotted behaviour name and a factory ``factory(name=..., context=..., **params)``
            returning a ``py_trees.behaviour.Behaviour``. ``context`` is the executor's ``LeafContext``
            (world, memory, event log).
    """


@hookspec
def mmf_register_model_backends(register: RegisterBackend) -> None:
    """Register planner model backends: ``register("minilm-seq2seq", factory)``.

    The factory is called as ``factory(**spec.model.backend_options)``.
    """


@hookspec
def mmf_register_paraphrasers(register: RegisterParaphraser) -> None:
    """Register command paraphrasers: ``register("lexical", factory)``.

    Args:
        register: takes a name and ``factory(spec, planner)``, where ``planner`` is the loaded ``PlannerModel``.
    """


@hookspec(firstresult=True)
def mmf_render_memory_context(spec: VehicleSpec, memory: MissionMemory, command: str) -> list[str] | None:
    """Context sentences for ``command``, replacing the keyword filter; first non-None result wins."""


@hookspec
def mmf_extra_operations(spec: VehicleSpec) -> list[Operation] | None:
    """Operations known only at call time (e.g. read from a missions file), added to the spec's."""


@hookspec
def mmf_build_extra_examples(spec: VehicleSpec, seed: int) -> list[dict[str, Any]] | None:
    """Extra dataset cases, in the external test-file format, appended to the training batches."""


@hookspec(firstresult=True)
def mmf_make_world(spec: VehicleSpec, scenario: Path | None, seed: int) -> World | None:
    """The simulator or world the vehicle's behaviours act on; first non-None result wins.

    The optional capabilities the framework uses (aliases, stop messages, a clock, ...) are the protocols
    of ``mmframework.world``.
    """


@hookspec(firstresult=True)
def mmf_ingest_logs(path: Path, vehicle: str | None) -> Any:
    """Turn a log file (e.g. a ROS bag) into an ``IngestResult``; first non-None result wins."""


@hookspec
def mmf_observe_manager_event(event: ManagerEvent) -> None:
    """Called for every manager step: prompts, plans, scores, dialogue, task results, events."""


@hookspec(firstresult=True)
def mmf_run_experiment(vehicle: str, out: Path, quick: bool, sessions: int | None, adapter: Path | None) -> Path | None:
    """Run the vehicle's experiment harness and return the report path; first non-None result wins.

    Args:
        vehicle: the vehicle name.
        out: the report folder.
        quick: a small, fast run (CI).
        sessions: sessions per set of experiments; None lets the plugin choose.
        adapter: a trained model folder to run instead of the spec's cached model (never with ``quick``);
            an implementation that does not take it ignores it.
    """


@hookspec(firstresult=True)
def mmf_describe_scene(spec: VehicleSpec, world: World) -> Scene | None:
    """The world's current state as a ``Scene`` (the web console's map, ``--plot``); first non-None result wins.

    Args:
        spec: the vehicle spec.
        world: the world ``make_world`` made, as it is now (called on the manager's thread).
    """
