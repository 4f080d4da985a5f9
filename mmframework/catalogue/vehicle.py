"""One loaded vehicle, as the host hands it out: the spec, its operations merged once, and its own hooks.

Every place that needs a vehicle's operations, tags, behaviours, decoding constraint or skip tag reads them
here, so the merge of the spec's operations with its plugin's ``mmf_extra_operations`` happens in one place.
The operations are asked of the plugin at every call: a plugin may read them from a file that changes while
a session runs (zeno_ros's missions file), and a vehicle object lives as long as its session.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

from mmframework.errors import MmfError
from mmframework.planner.backend import OutputConstraint, TagSequence

if TYPE_CHECKING:
    from mmframework.memory import MissionMemory
    from mmframework.scene import Scene
    from mmframework.spec.models import Operation, VehicleSpec
    from mmframework.world import World


class VehicleHooks(Protocol):
    """The per-vehicle hooks, called on the plugin that registered the vehicle only (``plugins.OwnerHooks``)."""

    def extra_operations(self, spec: VehicleSpec) -> list[Operation]:
        """Operations the plugin supplies now."""
        ...

    def render_memory_context(self, spec: VehicleSpec, memory: MissionMemory, command: str) -> list[str] | None:
        """The plugin's context sentences, or None for the keyword filter."""
        ...

    def build_extra_examples(self, spec: VehicleSpec, seed: int) -> list[dict[str, Any]]:
        """Extra dataset cases."""
        ...

    def make_world(self, spec: VehicleSpec, scenario: Path | None, seed: int) -> World | None:
        """The vehicle's world, or None."""
        ...

    def describe_scene(self, spec: VehicleSpec, world: World) -> Scene | None:
        """The world's scene, or None."""
        ...


class NoHooks:
    """The hooks of a vehicle outside any host (``Vehicle.of``): no plugin adds or answers anything."""

    def extra_operations(self, spec: VehicleSpec) -> list[Operation]:
        """No extra operations."""
        return []

    def render_memory_context(self, spec: VehicleSpec, memory: MissionMemory, command: str) -> list[str] | None:
        """No context hook: the keyword filter decides."""
        return None

    def build_extra_examples(self, spec: VehicleSpec, seed: int) -> list[dict[str, Any]]:
        """No extra cases."""
        return []

    def make_world(self, spec: VehicleSpec, scenario: Path | None, seed: int) -> World | None:
        """No world."""
        return None

    def describe_scene(self, spec: VehicleSpec, world: World) -> Scene | None:
        """No scene."""
        return None


@dataclass(frozen=True)
class Vehicle:
    """A loaded vehicle: its spec, the plugin that registered it and what the plugins contribute to it.

    Attributes:
        spec: the validated spec.
        path: the spec file.
        owner: the plugin that registered the vehicle; None for a spec no plugin registered (loaded by path
            under a name no plugin holds), whose per-vehicle hooks go to the plugins that register no vehicle.
        behaviours: behaviour name to leaf factory (every plugin's).
        model_backends: backend name to factory (every plugin's).
        paraphrasers: paraphraser name to factory (every plugin's).
        hooks: the per-vehicle hooks, dispatched to ``owner`` only.
    """

    spec: VehicleSpec
    path: Path | None = None
    owner: str | None = None
    behaviours: Mapping[str, Callable[..., Any]] = field(default_factory=dict)
    model_backends: Mapping[str, Callable[..., Any]] = field(default_factory=dict)
    paraphrasers: Mapping[str, Callable[..., Any]] = field(default_factory=dict)
    hooks: VehicleHooks = field(default_factory=NoHooks)

    @classmethod
    def of(cls, spec: VehicleSpec) -> Vehicle:
        """A vehicle outside any host: the spec alone, no plugin operations, context hook or world."""
        return cls(spec)

    def with_spec(self, spec: VehicleSpec) -> Vehicle:
        """The same vehicle with a changed spec (training overrides, a decision scheme): same owner and hooks.

        Unchecked, as ``PluginHost.vehicle_for``; the change must keep ``vehicle.name``, which picks the owner.
        """
        return replace(self, spec=spec)

    def model_backend(self, name: str) -> Callable[..., Any]:
        """The factory of the model backend ``name``.

        Raises:
            MmfError: No plugin registers it; the message lists those that are.
        """
        factory = self.model_backends.get(name)
        if factory is None:
            known = ", ".join(sorted(self.model_backends)) or "none"
            raise MmfError(f"unknown model backend {name!r} (known: {known})")
        return factory

    @property
    def has_plugins(self) -> bool:
        """Whether a host made this vehicle (its plugins answer its hooks), not ``Vehicle.of`` a bare spec."""
        return not isinstance(self.hooks, NoHooks)

    @property
    def name(self) -> str:
        """The vehicle's name (``vehicle.name`` of the spec)."""
        return self.spec.vehicle.name

    @property
    def skip_tag(self) -> str:
        """The tag that does nothing."""
        return self.spec.manager.skip_tag

    def extra_operations(self) -> list[Operation]:
        """The operations the plugin supplies now, those whose tag the spec does not declare, each once."""
        seen = set(self.spec.tags)
        extra: list[Operation] = []
        for op in self.hooks.extra_operations(self.spec):
            if op.tag not in seen:
                seen.add(op.tag)
                extra.append(op)
        return extra

    def operations(self) -> list[Operation]:
        """The spec's operations followed by the plugin's, now; a tag given twice is kept where it first appears."""
        return [*self.spec.operations, *self.extra_operations()]

    def tags(self) -> tuple[str, ...]:
        """The tags the planner may emit: those of ``operations()``, in order."""
        return tuple(op.tag for op in self.operations())

    def constraint(
        self, constrained: bool | None = None, *, tags: Sequence[str] | None = None
    ) -> OutputConstraint | None:
        """``TagSequence`` over ``tags()``, or None for free decoding (``model.constrained_decoding``, ``constrained``).

        A tag may follow itself as many times as it does at most in the spec's dataset plans. ``tags``: a
        snapshot of ``tags()`` the caller took already (one request's prompts and constraint agree).
        """
        if not (self.spec.model.constrained_decoding if constrained is None else constrained):
            return None
        return TagSequence(tuple(self.tags() if tags is None else tags), max_repeat=self._longest_tag_run)

    @cached_property
    def _longest_tag_run(self) -> int:
        # The spec is frozen: its dataset plans are read once, not at every command.
        return longest_tag_run(self.spec)

    def render_memory_context(self, memory: MissionMemory, command: str) -> list[str] | None:
        """The plugin's context sentences for ``command``, or None to use the keyword filter."""
        return self.hooks.render_memory_context(self.spec, memory, command)

    def build_extra_examples(self, seed: int) -> list[dict[str, Any]]:
        """The plugin's extra dataset cases."""
        return self.hooks.build_extra_examples(self.spec, seed)

    def make_world(self, scenario: Path | None = None, seed: int = 0) -> World | None:
        """The vehicle's world or simulator, or None when its plugin makes none."""
        return self.hooks.make_world(self.spec, scenario, seed)

    def describe_scene(self, world: World) -> Scene | None:
        """The world's current scene, or None when the plugin draws none."""
        return self.hooks.describe_scene(self.spec, world)


def as_vehicle(vehicle: Vehicle | VehicleSpec) -> Vehicle:
    """``vehicle`` itself, or a bare spec as a vehicle without plugin hooks (``Vehicle.of``)."""
    return vehicle if isinstance(vehicle, Vehicle) else Vehicle.of(vehicle)


def longest_tag_run(spec: VehicleSpec) -> int:
    """Most times one tag appears in a row in any of the spec's dataset plans (at least 1)."""
    longest = 1
    for entry in spec.dataset.plans:
        run = 1
        for before, tag in zip(entry.plan, entry.plan[1:], strict=False):
            run = run + 1 if tag == before else 1
            longest = max(longest, run)
    return longest
