"""Memory states for the examples: any values that keep the expected plan, and satisfy the constraints.

A plan's ``memory`` entry is a partial assignment; a list value (for a non-list field) means any of
those values. Unnamed fields take any value of their domain (``spec.values.domain``), or their default
when the domain is open. A state is kept only when every ``dataset.constraints`` expression is true and
it matches no assignment of a sibling plan (same request, other plan) that is not broader than its own:
a sibling's special case ("2 buoys: pass through") is taken out of a broader assignment ("any
number: find buoys"), so the plan stays the right one; the same states in two plans are an error.
"""

from __future__ import annotations

import itertools
import random
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import jinja2

from mmframework.errors import DatasetError
from mmframework.spec.values import domain
from mmframework.templating import environment

if TYPE_CHECKING:
    from mmframework.spec.models import MemoryField, VehicleSpec

Assignment = Mapping[str, Any]
State = tuple[Any, ...]

# Enumerating every combination is exact (an impossible assignment is reported, sampling is uniform);
# past this many combinations the sampler falls back to rejection sampling.
_ENUMERATION_LIMIT = 20_000
_REJECTION_TRIES = 2_000


def options(field: MemoryField, value: Any) -> list[Any]:
    """The values an assignment allows for ``field``: a list means any of them, except for list fields."""
    if isinstance(value, list) and field.type != "list":
        return list(value)
    return [value]


class StateSampler:
    """Draws full memory states for partial assignments; constraint results are cached per state."""

    def __init__(self, spec: VehicleSpec) -> None:
        self.spec = spec
        self.fields = list(spec.memory)
        self.names = [f.name for f in self.fields]
        expressions = spec.dataset.constraints
        self._constraints = [_compile(expr, i) for i, expr in enumerate(expressions)]
        # One call for all constraints: each jinja call costs a context; the single ones name a failing one.
        self._all = _compile(" and ".join(f"({e})" for e in expressions), 0) if expressions else None
        self._valid: dict[State, bool] = {}
        # Keyed by the assignment's spec path: the path fixes the assignment and its siblings.
        self._pools: dict[str, list[State]] = {}

    def allowed(self, state: State) -> bool:
        """True when ``state`` (values in field order) satisfies every constraint."""
        state = freeze_state(state)
        known = self._valid.get(state)
        if known is None:
            values = self.thawed(state)
            try:
                known = self._all is None or bool(self._all(**values))
            except Exception:  # noqa: BLE001 - the single checks below name the failing constraint
                known = all(_check(check, values, i) for i, check in enumerate(self._constraints))
            self._valid[state] = known
        return known

    def matches(self, state: State, assignment: Assignment) -> bool:
        """True when ``state`` fits the partial ``assignment``."""
        for name, value in assignment.items():
            index = self.names.index(name)
            if _freeze(state[index]) not in [_freeze(v) for v in options(self.fields[index], value)]:
                return False
        return True

    def narrower(self, a: Assignment, b: Assignment) -> bool:
        """True when every state fitting ``a`` fits ``b`` and ``b`` allows more: ``a`` is the special case."""
        strict = False
        for field in self.fields:
            allowed_a = options(field, a[field.name]) if field.name in a else domain(field)
            allowed_b = options(field, b[field.name]) if field.name in b else domain(field)
            if allowed_b is None or allowed_a == allowed_b:  # b leaves an open field free, or the same values
                strict = strict or (allowed_a is not None and allowed_b is None)
                continue
            if allowed_a is None or any(v not in allowed_b for v in allowed_a):
                return False
            strict = strict or len(allowed_a) < len(allowed_b)
        return strict

    def sample(
        self, rng: random.Random, assignment: Assignment, *, excluded: Sequence[Assignment] = (), where: str
    ) -> dict[str, Any]:
        """A full memory state fitting ``assignment``, the constraints, and none of ``excluded``.

        Args:
            rng: the random stream of the batch.
            assignment: the plan's partial assignment.
            excluded: assignments of sibling plans, whose states would expect another plan.
            where: dotted spec path of the assignment, for the error message.

        Raises:
            DatasetError: no state satisfies the assignment and the constraints.
        """
        pool = self.pool(assignment, excluded=excluded, where=where)
        if pool is not None:
            return self.thawed(rng.choice(pool))
        choices = self._choices(assignment)
        for _ in range(_REJECTION_TRIES):
            state = tuple(rng.choice(values) for values in choices)
            if self._keep(state, excluded):
                return self.thawed(state)
        raise DatasetError(
            f"{where}: no memory state found in {_REJECTION_TRIES} tries that satisfies this "
            "assignment, the dataset constraints and the sibling plans' assignments"
        )

    def pool(self, assignment: Assignment, *, excluded: Sequence[Assignment] = (), where: str) -> list[State] | None:
        """Every state ``sample`` draws from for ``assignment``; None past the enumeration limit.

        Raises:
            DatasetError: no state satisfies the assignment and the constraints.
        """
        pool = self._pools.get(where)
        if pool is not None:
            return pool
        choices = self._choices(assignment)
        size = 1
        for values in choices:
            size *= len(values)
        if size > _ENUMERATION_LIMIT:
            return None
        pool = [s for s in itertools.product(*choices) if self._keep(s, excluded)]
        if not pool:
            raise DatasetError(
                f"{where}: no memory state satisfies this assignment, the dataset "
                "constraints and the sibling plans' assignments"
            )
        self._pools[where] = pool
        return pool

    def _choices(self, assignment: Assignment) -> list[list[Any]]:
        return [
            [_freeze(v) for v in (options(f, assignment[f.name]) if f.name in assignment else _domain_or_default(f))]
            for f in self.fields
        ]

    def keeps(self, state: State, assignment: Assignment, excluded: Sequence[Assignment]) -> bool:
        """True when ``sample`` could draw ``state`` for ``assignment`` with these ``excluded`` siblings."""
        state = freeze_state(state)
        return self.matches(state, assignment) and self._keep(state, excluded)

    def thawed(self, state: State) -> dict[str, Any]:
        """``state`` as field values (lists for list fields)."""
        return {f.name: list(v) if f.type == "list" else v for f, v in zip(self.fields, state, strict=True)}

    def _keep(self, state: State, excluded: Sequence[Assignment]) -> bool:
        return self.allowed(state) and not any(self.matches(state, other) for other in excluded)


def freeze_state(values: Sequence[Any]) -> State:
    """A state as a hashable tuple: list values become tuples."""
    return tuple(_freeze(v) for v in values)


def _freeze(value: Any) -> Any:
    return tuple(value) if isinstance(value, list) else value


def _domain_or_default(field: MemoryField) -> list[Any]:
    values = domain(field)
    return values if values is not None else [field.default]


def _compile(expression: str, index: int) -> Callable[..., Any]:
    try:
        return environment().compile_expression(expression, undefined_to_none=False)
    except jinja2.TemplateSyntaxError as exc:
        raise DatasetError(f"dataset.constraints.{index}: syntax error in {expression!r}: {exc.message}") from None


def _check(check: Callable[..., Any], values: dict[str, Any], index: int) -> bool:
    try:
        return bool(check(**values))
    except jinja2.UndefinedError as exc:
        raise DatasetError(f"dataset.constraints.{index}: {exc.message} (names available: memory fields)") from None
    except jinja2.exceptions.SecurityError as exc:
        raise DatasetError(f"dataset.constraints.{index}: refused by the sandbox: {exc}") from None
    except Exception as exc:  # noqa: BLE001 - a user expression can raise whatever Python raises
        raise DatasetError(f"dataset.constraints.{index}: {type(exc).__name__}: {exc}") from None
