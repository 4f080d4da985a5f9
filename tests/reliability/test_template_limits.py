"""Resource bombs in user templates stop with one clear error, quickly; ordinary templates render as before."""

from __future__ import annotations

import pytest

from mmframework.errors import SpecError
from mmframework.templating import MAX_OUTPUT, environment, render_string

BOMBS = {
    "string repetition": "{{ 'a' * 10000000000 }}",
    "list repetition": "{{ [1] * 10000000000 }}",
    "nested range loops": "{% for i in range(100000) %}{% for j in range(100000) %}{% endfor %}{% endfor %}",
    "nested loops over strings": "{% for i in 'a' * 100000 %}{% for j in 'a' * 100000 %}{% endfor %}{% endfor %}",
    "range items": "{% for i in range(1000) %}{{ range(100000)|sum }}{% endfor %}",
    "huge power": "{{ 9 ** 9999999 }}",
    "printf width": "{{ '%0999999999d' % 1 }}",
    "format filter width": "{{ '%999999999s'|format('x') }}",
    "str.format width": "{{ '{:>9999999999}'.format(1) }}",
    "str.format nested width": "{{ '{:>{}}'.format(1, 9999999999) }}",
    "center filter": "{{ 'a'|center(10000000000) }}",
    "ljust method": "{{ 'a'.ljust(10000000000) }}",
    "join separator": "{{ range(99999)|join('x' * 99999) }}",
    "replace growth": "{{ ('a' * 100000).replace('a', 'a' * 100000) }}",
    "namespace doubling": "{% set ns = namespace(s='ab') %}{% for i in range(60) %}{% set ns.s = ns.s ~ ns.s %}"
    "{% endfor %}{{ ns.s }}",
    "long output": "{% for i in range(100000) %}{{ 'abcdefghij' }}{% endfor %}",
    "mutation": "{% set x = [] %}{% for i in range(10) %}{{ x.append('a' * 100000) }}{% endfor %}",
}


@pytest.mark.parametrize("source", BOMBS.values(), ids=BOMBS.keys())
def test_a_bomb_is_a_spec_error(source: str) -> None:
    with pytest.raises(SpecError, match=r"^memory\.x\.render: template (too costly|refused by the sandbox)"):
        render_string(source, {}, where="memory.x.render")


@pytest.mark.parametrize(
    ("source", "expected"),
    [
        ("{% for i in range(3) %}{{ i }}{% if not loop.last %}, {% endif %}{% endfor %}", "0, 1, 2"),
        ("{{ 'ab' * 3 }}|{{ [1, 2] + [3] }}|{{ '%03d' % 7 }}|{{ '{:>4}'.format('x') }}", "ababab|[1, 2, 3]|007|   x"),
        ("{{ names|join(', ') }} {{ 'a-b'|replace('-', '+') }} {{ 'x'|center(5) }}", "a, b a+b   x  "),
        ("{% set ns = namespace(n=0) %}{% for i in range(4) %}{% set ns.n = ns.n + i %}{% endfor %}{{ ns.n }}", "6"),
        ("{{ 2 ** 10 }} {{ range(5)|sum }}", "1024 10"),
    ],
)
def test_ordinary_templates_render_as_before(source: str, expected: str) -> None:
    assert render_string(source, {"names": ["a", "b"]}) == expected


def test_output_up_to_the_limit_renders() -> None:
    assert len(render_string("{{ 'a' * n }}", {"n": MAX_OUTPUT})) == MAX_OUTPUT


def test_each_render_gets_its_own_budget() -> None:
    source = "{% for i in range(90000) %}{% endfor %}done"  # 90,000 range items and 90,000 iterations
    assert [render_string(source, {}) for _ in range(3)] == ["done"] * 3


def test_constraint_expressions_are_bounded_too() -> None:
    check = environment().compile_expression("(range(150000)|list|length) + (range(150000)|list|length) > 0")
    with pytest.raises(Exception, match="range"):
        check()


def test_runtime_errors_in_a_template_are_spec_errors() -> None:
    with pytest.raises(SpecError, match=r"template failed: ZeroDivisionError"):
        render_string("{{ 1 // 0 }}", {})
