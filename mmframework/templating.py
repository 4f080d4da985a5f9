"""The one jinja2 environment: sandboxed, strict about undefined names, never autoescaped (plain text).

jinja2's ``SandboxedEnvironment`` stops attribute escapes but not resource bombs: ``{{ 'a' * 10**10 }}``
allocates 10 GB and two nested ``range(100000)`` loops run 10^10 times. ``LimitedSandbox`` gives every
render a work budget (loop iterations and ``range`` items), checks operators and methods that multiply a
value's size before they run, and ``render_string`` stops reading output past ``MAX_OUTPUT``. Mutating
methods (``list.append``) are refused, as in jinja2's ``ImmutableSandboxedEnvironment``, so a loop cannot
pile values up.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Iterator
from functools import lru_cache
from pathlib import Path
from typing import Any

import jinja2
from jinja2 import nodes, pass_context
from jinja2.exceptions import SecurityError
from jinja2.nodes import EvalContext
from jinja2.runtime import Context
from jinja2.sandbox import ImmutableSandboxedEnvironment, SandboxedEnvironment
from jinja2.utils import Namespace

from mmframework.errors import MmfError, SpecError

MAX_OUTPUT = 200_000
"""Longest text one render may produce, and longest string or list an expression may build (characters)."""

MAX_WORK = 200_000
"""Loop iterations plus ``range`` items one render may take."""

MAX_POWER_BITS = 100_000
"""Largest integer ``**`` may build, in bits."""

_COUNTED = "_mmf_counted"
_BUDGET_ATTR = "_mmf_work_left"
# printf-style (%10000d, %.*f) and str.format ({:>10000}) widths that would build huge strings.
_PRINTF_WIDTH = re.compile(r"%[-#0 +]*(?:\*|\d{6,})|%[-#0 +]*\d*\.(?:\*|\d{6,})")
_FORMAT_WIDTH = re.compile(r"\{[^{}]*:[^{}]*(?:\d{6,}|\{)")
_WIDTH_METHODS = frozenset({"center", "ljust", "rjust", "zfill", "expandtabs"})


class TemplateLimitError(SecurityError):
    """A template that would take more work or memory than a render is allowed."""


def _sized(value: object) -> bool:
    return isinstance(value, (str, list, tuple, bytes))


def _check_size(length: int, what: str) -> None:
    if length > MAX_OUTPUT:
        msg = f"{what} would be {length} long (at most {MAX_OUTPUT})"
        raise TemplateLimitError(msg)


def _spend(context: Context, amount: int) -> None:
    # The budget lives on the render's own evaluation context, so every render starts with a full one.
    eval_ctx = context.eval_ctx
    left: int = getattr(eval_ctx, _BUDGET_ATTR, MAX_WORK) - amount
    if left < 0:
        msg = f"template takes more than {MAX_WORK} loop iterations and range() items"
        raise TemplateLimitError(msg)
    setattr(eval_ctx, _BUDGET_ATTR, left)


# pass_context, not pass_eval_context: jinja2 never constant-folds a pass_context filter at compile time,
# which would spend a compile-time budget and hand every render the same exhausted iterator.
@pass_context
def _counted(context: Context, iterable: Iterable[Any]) -> Iterator[Any]:
    for item in iterable:
        _spend(context, 1)
        yield item


@pass_context
def _budget_range(context: Context, *args: int) -> range:
    items = range(*args)
    _spend(context, len(items))
    return items


class _BoundedNamespace(Namespace):
    """``namespace()`` whose attributes cannot grow past the size limit (``ns.s = ns.s ~ ns.s`` in a loop)."""

    def __setitem__(self, name: str, value: Any) -> None:
        if _sized(value):
            _check_size(len(value), f"namespace attribute {name!r}")
        super().__setitem__(name, value)


def _repeat_length(left: Any, right: Any) -> int | None:
    for seq, count in ((left, right), (right, left)):
        if _sized(seq) and isinstance(count, int):
            return len(seq) * max(count, 0)
    return None


class LimitedSandbox(ImmutableSandboxedEnvironment):
    """``ImmutableSandboxedEnvironment`` with a per-render work budget and size checks (see module doc)."""

    intercepted_binops = frozenset({"*", "**", "+", "%"})

    def __init__(self, **options: Any) -> None:
        super().__init__(**options)
        self.filters[_COUNTED] = _counted
        self.globals["range"] = _budget_range
        self.globals["namespace"] = _BoundedNamespace
        for name in ("center", "indent", "format", "join", "replace"):
            self.filters[name] = _checked_filter(name, self.filters[name])

    def _generate(
        self, source: nodes.Template, name: str | None, filename: str | None, defer_init: bool = False
    ) -> str:
        # Every for loop iterates through the counting filter, so nested loops spend one budget.
        for loop in source.find_all(nodes.For):
            loop.iter = nodes.Filter(loop.iter, _COUNTED, [], [], None, None, lineno=loop.lineno)
        generated: str = super()._generate(source, name, filename, defer_init)
        return generated

    def call_binop(self, context: Context, operator_name: str, left: Any, right: Any) -> Any:
        """Check the size of ``*``, ``+``, ``%`` and ``**`` results before computing them."""
        if operator_name == "*":
            length = _repeat_length(left, right)
            if length is not None:
                _check_size(length, "repeated value")
        elif operator_name == "+" and _sized(left) and _sized(right):
            _check_size(len(left) + len(right), "joined value")
        elif operator_name == "**" and isinstance(left, int) and isinstance(right, int):
            if right > 0 and abs(left) > 1 and abs(left).bit_length() * right > MAX_POWER_BITS:
                msg = f"power result would exceed {MAX_POWER_BITS} bits"
                raise TemplateLimitError(msg)
        elif operator_name == "%" and isinstance(left, str) and _PRINTF_WIDTH.search(left):
            msg = "format width or precision too large"
            raise TemplateLimitError(msg)
        return super().call_binop(context, operator_name, left, right)

    def call(__self, __context: Context, __obj: Any, *args: Any, **kwargs: Any) -> Any:
        """Check size-multiplying str methods before the call and every str or list result after it."""
        owner = getattr(__obj, "__self__", None)
        method = getattr(__obj, "__name__", "")
        if isinstance(owner, str):
            if method in _WIDTH_METHODS:
                widths = [a for a in (*args, *kwargs.values()) if isinstance(a, int)]
                _check_size(max(widths, default=0), f"str.{method} width")
            elif method == "replace" and len(args) >= 2 and isinstance(args[1], str):
                _check_size(len(owner) * (len(args[1]) + 1) + len(args[1]), "replaced text")
            elif method == "join" and args:
                items = list(args[0])
                _check_size(len(owner) * len(items), "joined text")
                args = (items, *args[1:])
        result = super().call(__context, __obj, *args, **kwargs)
        if _sized(result):
            _check_size(len(result), "value")
        return result

    def wrap_str_format(self, value: Any) -> Callable[..., str] | None:
        """``str.format`` as jinja2 sandboxes it, refused for field widths that build huge strings."""
        wrapped = super().wrap_str_format(value)
        if wrapped is not None and _FORMAT_WIDTH.search(value.__self__):
            msg = "format width or precision too large"
            raise TemplateLimitError(msg)
        return wrapped


def _checked_filter(name: str, original: Callable[..., Any]) -> Callable[..., Any]:
    """Wrap a jinja2 filter that can build a value much larger than its input."""

    def checked(*args: Any, **kwargs: Any) -> Any:
        values = [a for a in args if not isinstance(a, (EvalContext, Context))]
        if name in ("center", "indent"):
            widths = [a for a in (*values[1:], *kwargs.values()) if isinstance(a, int) and not isinstance(a, bool)]
            _check_size(max(widths, default=0), f"{name} width")
        elif name == "format" and values and isinstance(values[0], str) and _PRINTF_WIDTH.search(values[0]):
            msg = "format width or precision too large"
            raise TemplateLimitError(msg)
        elif name == "join" and values and not isinstance(values[0], str):
            items = values[0] if isinstance(values[0], (list, tuple)) else list(values[0])
            separator = values[1] if len(values) > 1 else kwargs.get("d", "")
            _check_size(len(str(separator)) * len(items), "joined text")
            if items is not values[0]:  # an iterator, read once: hand the filter the list
                args = tuple(items if a is values[0] else a for a in args)
        elif name == "replace" and len(values) >= 3:
            _check_size(len(str(values[0])) * (len(str(values[2])) + 1), "replaced text")
        result = original(*args, **kwargs)
        if _sized(result):
            _check_size(len(result), f"{name} result")
        return result

    # Keep jinja2's pass_eval_context / pass_context marker, so the filter gets the same arguments.
    pass_arg = getattr(original, "jinja_pass_arg", None)
    if pass_arg is not None:
        checked.jinja_pass_arg = pass_arg  # type: ignore[attr-defined]
    checked.__name__ = f"checked_{name}"
    return checked


@lru_cache(maxsize=1)
def environment() -> SandboxedEnvironment:
    """A sandboxed environment for user-written templates (spec sentences, prompts, scaffold).

    It bounds each render's work and the size of what it builds (``LimitedSandbox``).
    """
    env = LimitedSandbox(
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=False,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
    )
    return env


@lru_cache(maxsize=512)
def compile_template(source: str) -> jinja2.Template:
    """Compile a template string once; raises jinja2.TemplateSyntaxError."""
    return environment().from_string(source)


def render_string(source: str, values: dict[str, Any], *, where: str = "template") -> str:
    """Render ``source`` with ``values``; any jinja2 problem becomes a SpecError naming ``where``."""
    try:
        return _render_bounded(compile_template(source), values)
    except jinja2.UndefinedError as exc:
        raise SpecError(f"template uses an undefined variable: {exc.message}", field=where) from None
    except jinja2.TemplateSyntaxError as exc:
        raise SpecError(f"template syntax error: {exc.message}", field=where) from None
    except TemplateLimitError as exc:
        raise SpecError(f"template too costly: {exc}", field=where) from None
    except jinja2.exceptions.SecurityError as exc:
        raise SpecError(f"template refused by the sandbox: {exc}", field=where) from None
    except MmfError:
        raise
    except RecursionError:
        raise SpecError("template recurses too deeply", field=where) from None
    except Exception as exc:  # noqa: BLE001 - a user template can raise whatever its expressions raise
        raise SpecError(f"template failed: {type(exc).__name__}: {exc}", field=where) from None


def _render_bounded(template: jinja2.Template, values: dict[str, Any]) -> str:
    # Read the output piece by piece, so a template writing gigabytes stops at the limit.
    parts: list[str] = []
    size = 0
    for part in template.generate(**values):
        size += len(part)
        if size > MAX_OUTPUT:
            msg = f"output longer than {MAX_OUTPUT} characters"
            raise TemplateLimitError(msg)
        parts.append(part)
    return "".join(parts)


def render_file(path: Path, values: dict[str, Any]) -> str:
    """Render a template file with ``values``."""
    try:
        source = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise SpecError(f"cannot read template: {exc}", file=str(path)) from None
    try:
        return render_string(source, values, where="template")
    except SpecError as exc:
        raise SpecError(exc.reason, file=str(path), hint=exc.hint) from None
