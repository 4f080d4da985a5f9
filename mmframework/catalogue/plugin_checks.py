"""Checks that every name a spec gives the plugins resolves, so `mmf validate` fails where `tree` or `train` would.

The spec models check what the spec alone decides (a subtree, a memory field); these names need the
loaded plugins: behaviours, the model backend and its options, the paraphraser, the manager's tags
(which may come from a plugin's ``extra_operations``), and the vehicle name an installed plugin may hold.
The errors name the field; ``catalogue.checks`` adds the file and line.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Iterator, Mapping
from typing import TYPE_CHECKING, Any

from mmframework.errors import SpecError

if TYPE_CHECKING:
    from mmframework.plugins import Registry
    from mmframework.spec.models import TreeNode, VehicleSpec

    from .vehicle import Vehicle

# Every leaf factory is called as factory(name=..., context=..., **params).
_LEAF_ARGUMENTS = frozenset({"name", "context"})


def check_plugin_names(vehicle: Vehicle, vehicles: Registry, *, registered_as: str | None) -> None:
    """Raise one ``field: problem`` SpecError for the first name the plugins do not know.

    Args:
        vehicle: the loaded vehicle: its spec, the plugins' contributions and its operations.
        vehicles: every registered vehicle.
        registered_as: the vehicle name the spec was looked up by, or None when given as a file.
    """
    spec = vehicle.spec
    _check_vehicle_name(spec, vehicles, registered_as)
    _check_backend(spec, vehicle.model_backends)
    _check_registered(spec.confidence.paraphraser, vehicle.paraphrasers, "paraphraser", "confidence.paraphraser")
    for field, behaviour, params in _leaves(spec):
        _check_behaviour(field, behaviour, params, vehicle.behaviours)
    tags = list(vehicle.tags())
    _check_manager_tags(spec, tags)
    _check_plan_tags(spec, tags)


def _known(names: Any) -> str:
    listed = sorted(names)
    return ", ".join(listed) if listed else "none registered"


def _check_registered(name: str, items: Mapping[str, Any], kind: str, field: str) -> None:
    if name not in items:
        raise SpecError(
            f"unknown {kind} {name!r} (known: {_known(items)})",
            field=field,
            hint="see `mmf plugins` for what is loaded",
        )


def _check_vehicle_name(spec: VehicleSpec, vehicles: Registry, registered_as: str | None) -> None:
    # A spec file given by path may carry an installed vehicle's name on purpose: it is a variant of that
    # vehicle (a refit schedule) and shares its models. A registered spec must not claim another
    # plugin's vehicle name: its models, datasets and `mmf train NAME` would mix with that vehicle's.
    if registered_as is None:
        return
    name = spec.vehicle.name
    owner = vehicles.owners.get(registered_as, "?")
    if name in vehicles.items and name != registered_as and vehicles.owners[name] != owner:
        raise SpecError(
            f"vehicle name {name!r} is taken by the installed vehicle of plugin {vehicles.owners[name]!r} "
            f"(this spec is registered as {registered_as!r} by {owner!r})",
            field="vehicle.name",
            hint="give this vehicle its own name: models and datasets are stored by vehicle name",
        )


def _check_backend(spec: VehicleSpec, backends: Mapping[str, Callable[..., Any]]) -> None:
    _check_registered(spec.model.backend, backends, "model backend", "model.backend")
    options = spec.model.backend_options
    accepted = keyword_parameters(backends[spec.model.backend])
    if accepted is None:
        return
    for key, value in options.items():
        field = f"model.backend_options.{key}"
        if key not in accepted:
            raise SpecError(
                f"unknown option {key!r} of backend {spec.model.backend!r} (known: {_known(accepted)})", field=field
            )
        _check_type(accepted[key], value, field)


def keyword_parameters(factory: Callable[..., Any]) -> dict[str, inspect.Parameter] | None:
    """The keyword parameters of a factory, or None when it takes any keyword (``**options``)."""
    try:
        params = inspect.signature(factory).parameters
    except (TypeError, ValueError):
        return None
    if any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params.values()):
        return None
    kinds = (inspect.Parameter.KEYWORD_ONLY, inspect.Parameter.POSITIONAL_OR_KEYWORD)
    accepted = {name: p for name, p in params.items() if p.kind in kinds}
    # Annotations are strings under `from __future__ import annotations`; the return type may be
    # imported for type checking only, so each parameter's annotation is evaluated on its own.
    owner = getattr(factory, "__init__", factory) if inspect.isclass(factory) else factory
    scope = getattr(owner, "__globals__", {})
    for name, p in accepted.items():
        if isinstance(p.annotation, str):
            try:
                accepted[name] = p.replace(annotation=eval(p.annotation, dict(scope)))
            except Exception:  # noqa: BLE001 - an annotation that does not evaluate is not checked
                accepted[name] = p.replace(annotation=inspect.Parameter.empty)
    return accepted


def _check_type(parameter: inspect.Parameter, value: Any, field: str) -> None:
    annotation = parameter.annotation
    if annotation is inspect.Parameter.empty:
        return
    from pydantic import TypeAdapter, ValidationError

    try:
        adapter: TypeAdapter[Any] = TypeAdapter(annotation)
    except Exception:  # noqa: BLE001 - an annotation pydantic cannot check is left to the call
        return
    try:
        adapter.validate_python(value, strict=True)
    except ValidationError:
        shown = repr(value)
        shown = shown if len(shown) <= 200 else shown[:200] + "..."
        expected = getattr(annotation, "__name__", None) or str(annotation)
        raise SpecError(f"must be {expected}, got {type(value).__name__} {shown}", field=field) from None


def _leaves(spec: VehicleSpec) -> Iterator[tuple[str, str, dict[str, Any]]]:
    """Every behaviour leaf of every subtree: its dotted field path, behaviour name and params."""
    for name, root in spec.behavior_trees.items():
        yield from _walk(root, f"behavior_trees.{name}")


def _walk(node: TreeNode, path: str) -> Iterator[tuple[str, str, dict[str, Any]]]:
    from mmframework.spec.models import BehaviourNode, CompositeNode, DecoratorNode

    if isinstance(node, BehaviourNode):
        yield path, node.behaviour, node.params
    elif isinstance(node, CompositeNode):
        for i, child in enumerate(node.children):
            yield from _walk(child, f"{path}.children.{i}")
    elif isinstance(node, DecoratorNode):
        yield from _walk(node.child, f"{path}.child")


def _check_behaviour(
    path: str, behaviour: str, params: dict[str, Any], leaves: Mapping[str, Callable[..., Any]]
) -> None:
    _check_registered(behaviour, leaves, "behaviour", f"{path}.behaviour")
    accepted = keyword_parameters(leaves[behaviour])
    if accepted is None:
        return
    for key in params:
        if key not in accepted or key in _LEAF_ARGUMENTS:
            known = sorted(set(accepted) - _LEAF_ARGUMENTS)
            raise SpecError(
                f"unknown parameter {key!r} of behaviour {behaviour!r} (known: {_known(known)})",
                field=f"{path}.params.{key}",
            )
        _check_type(accepted[key], params[key], f"{path}.params.{key}")
    for key, parameter in accepted.items():
        if key not in _LEAF_ARGUMENTS and parameter.default is inspect.Parameter.empty and key not in params:
            raise SpecError(f"behaviour {behaviour!r} needs parameter {key!r}", field=f"{path}.params")


def _check_manager_tags(spec: VehicleSpec, tags: list[str]) -> None:
    if spec.manager.skip_tag not in tags:
        raise SpecError(
            f"skip tag {spec.manager.skip_tag!r} is not an operation (known: {_short_list(tags)})",
            field="manager.skip_tag",
            hint="declare it under operations, without a subtree",
        )
    for i, tag in enumerate(spec.manager.repeat_check_tags or []):
        if tag not in tags:
            raise SpecError(f"unknown tag {tag!r} (known: {_short_list(tags)})", field=f"manager.repeat_check_tags.{i}")


def _check_plan_tags(spec: VehicleSpec, tags: list[str]) -> None:
    # The spec alone checks plan tags only when it declares every operation; with an operations_source
    # the rest come from a plugin, known once the plugins are loaded.
    if spec.operations_source is None:
        return
    for i, plan in enumerate(spec.dataset.plans):
        path = f"dataset.plans.{i}"
        named = [(f"{path}.plan.{j}", t) for j, t in enumerate(plan.plan)]
        named += [(f"{path}.repeat_previous.{j}", t) for j, t in enumerate(plan.repeat_previous)]
        for k, corr in enumerate(plan.corrections):
            named += [(f"{path}.corrections.{k}.previous.{j}", t) for j, t in enumerate(corr.previous)]
        if plan.failure is not None:
            named.append((f"{path}.failure.task", plan.failure.task))
            named += [(f"{path}.failure.remaining.{j}", t) for j, t in enumerate(plan.failure.remaining)]
        for field, tag in named:
            if tag not in tags:
                raise SpecError(
                    f"unknown tag {tag!r} (known: {_short_list(tags)})",
                    field=field,
                    hint=f"operations come from the spec and {spec.operations_source!r}",
                )


def _short_list(names: list[str], limit: int = 12) -> str:
    shown = ", ".join(names[:limit])
    return shown + (f", ... ({len(names) - limit} more)" if len(names) > limit else "")
