"""The ports of a leaf, as BT.CPP's TreeNodesModel declares them: its parameters and the memory it touches.

A leaf factory is called ``factory(name=..., context=..., **params)``; each keyword parameter is an input
port (with its default, when it has one), and a ``Step`` subclass's ``reads``/``writes`` memory fields are
input/output ports whose value is the blackboard entry of the same name (``{yellow_buoys}``).
"""

from __future__ import annotations

import inspect
import types
import typing
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from mmframework.bt.leaves import CheckMemory, Step
from mmframework.catalogue.plugin_checks import keyword_parameters
from mmframework.spec.btcpp import JSON_PREFIX, JSON_TYPE, STRING_TYPE, encode_value

from .errors import ExportError

_LEAF_ARGUMENTS = frozenset({"name", "context"})
_RESERVED = frozenset({"name", "ID"})
_SIMPLE_TYPES: dict[type, str] = {bool: "bool", int: "int", float: "double", str: STRING_TYPE}
_MEMORY_TYPES = {"bool": "bool", "int": "int", "str": STRING_TYPE, "list": JSON_TYPE}


@dataclass(frozen=True)
class Port:
    """One port of a leaf's model entry."""

    name: str
    direction: str  # input, output, inout
    type: str
    default: str | None
    description: str = ""

    @property
    def memory(self) -> bool:
        """Whether the port is a memory field on the blackboard (its default is ``{field}``)."""
        return self.default == "{" + self.name + "}"


@dataclass(frozen=True)
class LeafModel:
    """A leaf as the TreeNodesModel declares it."""

    behaviour: str
    kind: str  # Action or Condition
    ports: tuple[Port, ...]

    def port(self, name: str) -> Port:
        """The port of that name."""
        return next(p for p in self.ports if p.name == name)


def leaf_model(
    behaviour: str,
    factory: Callable[..., Any],
    used_params: Iterable[Mapping[str, Any]],
    memory_types: Mapping[str, str],
) -> LeafModel:
    """The model entry of one behaviour.

    Args:
        behaviour: the registered name (``zeno.survey``).
        factory: its factory.
        used_params: the ``params`` of every node of the export that uses it (typing ports a signature
            does not type, and naming those of a factory that takes ``**params``).
        memory_types: memory field name to its spec type.

    Raises:
        ExportError: a parameter or memory field that cannot be a BT.CPP port.
    """
    uses = list(used_params)
    accepted = keyword_parameters(factory)
    names: list[str] = [] if accepted is None else [n for n in accepted if n not in _LEAF_ARGUMENTS]
    for params in uses:
        names += [k for k in params if k not in names]
    ports: list[Port] = []
    for name in names:
        _check_port_name(behaviour, name)
        parameter = accepted.get(name) if accepted is not None else None
        values = [params[name] for params in uses if name in params]
        port_type = _port_type(parameter, values)
        default = None
        if parameter is not None and parameter.default is not inspect.Parameter.empty:
            # None says "optional" to the importer: a port without default is required.
            default = (
                JSON_PREFIX + "null"
                if parameter.default is None
                else _encoded(behaviour, name, parameter.default, port_type)
            )
        ports.append(Port(name, "input", port_type, default))
    reads, writes = _memory_of(factory)
    for field in [*reads, *(w for w in writes if w not in reads)]:
        _check_port_name(behaviour, field)
        if field in names:
            msg = f"behaviour {behaviour!r}: memory field {field!r} is also a parameter (BT.CPP has one port namespace)"
            raise ExportError(msg)
        direction = "inout" if field in reads and field in writes else ("input" if field in reads else "output")
        kind = _MEMORY_TYPES.get(memory_types.get(field, ""), JSON_TYPE)
        ports.append(Port(field, direction, kind, "{" + field + "}", f"memory field {field}"))
    kind = "Condition" if isinstance(factory, type) and issubclass(factory, CheckMemory) else "Action"
    return LeafModel(behaviour, kind, tuple(ports))


def encode_param(behaviour: str, name: str, value: Any, port: Port) -> str:
    """The attribute text of one parameter of a leaf.

    Raises:
        ExportError: a value XML cannot carry.
    """
    return _encoded(behaviour, name, value, port.type)


def _encoded(behaviour: str, name: str, value: Any, port_type: str) -> str:
    if isinstance(value, str) and len(value) >= 3 and value.startswith("{") and value.endswith("}"):
        msg = f"behaviour {behaviour!r}: parameter {name!r} = {value!r} would read as a blackboard entry in BT.CPP"
        raise ExportError(msg)
    try:
        return encode_value(value, port_type)
    except ValueError as exc:
        msg = f"behaviour {behaviour!r}: parameter {name!r}: {exc}"
        raise ExportError(msg) from None


def _check_port_name(behaviour: str, name: str) -> None:
    if name in _RESERVED or not name[:1].isalpha() or not name.isidentifier():
        msg = f"behaviour {behaviour!r}: {name!r} cannot be a BT.CPP port name (a letter first, not name or ID)"
        raise ExportError(msg)


def _memory_of(factory: Callable[..., Any]) -> tuple[tuple[str, ...], tuple[str, ...]]:
    if isinstance(factory, type) and issubclass(factory, Step):
        return tuple(factory.reads), tuple(factory.writes)
    return (), ()


def _port_type(parameter: inspect.Parameter | None, values: list[Any]) -> str:
    annotation = parameter.annotation if parameter is not None else inspect.Parameter.empty
    from_annotation = _annotation_type(annotation)
    if from_annotation is not None:
        return from_annotation
    kinds = {_SIMPLE_TYPES.get(type(v)) for v in values if v is not None}
    if parameter is not None and parameter.default not in (inspect.Parameter.empty, None):
        kinds.add(_SIMPLE_TYPES.get(type(parameter.default)))
    if kinds == {"int", "double"}:
        return "double"
    if len(kinds) == 1 and None not in kinds:
        return kinds.pop()  # type: ignore[return-value]
    return JSON_TYPE


def _annotation_type(annotation: Any) -> str | None:
    if isinstance(annotation, type):
        return _SIMPLE_TYPES.get(annotation)
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        inner = [a for a in typing.get_args(annotation) if a is not type(None)]
        return _annotation_type(inner[0]) if len(inner) == 1 else None
    return None


__all__ = ["LeafModel", "Port", "encode_param", "leaf_model"]
