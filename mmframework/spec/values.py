"""Checks that a memory value fits its field's declared type and range."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from mmframework.text import MAX_COMMAND, text_problem

if TYPE_CHECKING:
    from .models import MemoryField

_PYTHON_TYPES: dict[str, type] = {"bool": bool, "int": int, "str": str, "list": list}


def check_memory_value(field: MemoryField, value: Any, *, where: str = "value") -> None:
    """Raise ValueError when ``value`` does not fit ``field``.

    Args:
        field: the memory field declaration.
        value: the candidate value.
        where: what the value is, for the message ("default", "memory.yellow_buoys").
    """
    expected = _PYTHON_TYPES[field.type]
    value_any: Any = value
    # bool is an int subclass in Python; a YAML 'true' must not pass as a count.
    if not isinstance(value, expected) or (field.type == "int" and isinstance(value, bool)):
        msg = f"{where} of {field.name!r} must be {field.type}, got {type(value).__name__} {value!r}"
        raise ValueError(msg)
    # Text reaches the prompt: it is held to what an operator may type (no lone surrogate, no control character).
    for item in value_any if field.type == "list" else [value_any]:
        problem = text_problem(item, limit=MAX_COMMAND) if isinstance(item, str) else None
        if problem is not None:
            msg = f"{where} of {field.name!r} {problem}"
            raise ValueError(msg)
    if field.type == "int":
        if field.minimum is not None and value_any < field.minimum:
            msg = f"{where} of {field.name!r} is {value}, below minimum {field.minimum}"
            raise ValueError(msg)
        if field.maximum is not None and value_any > field.maximum:
            msg = f"{where} of {field.name!r} is {value}, above maximum {field.maximum}"
            raise ValueError(msg)
    if field.choices is not None:
        items: list[Any] = list(value_any) if field.type == "list" else [value_any]
        for item in items:
            if item not in field.choices:
                msg = f"{where} of {field.name!r} has {item!r}, not one of {', '.join(map(str, field.choices))}"
                raise ValueError(msg)


def domain(field: MemoryField) -> list[Any] | None:
    """Every value a field can take, when that set is small and known; None otherwise."""
    if field.type == "bool":
        return [False, True]
    if field.type == "int" and field.minimum is not None and field.maximum is not None:
        return list(range(field.minimum, field.maximum + 1))
    if field.type == "str" and field.choices:
        return list(field.choices)
    return None
