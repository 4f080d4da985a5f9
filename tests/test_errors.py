"""The one text-clipping helper: an error quoting a huge value stays one short line that says how long it was."""

from __future__ import annotations

from mmframework.errors import QUOTE_LIMIT, SpecError, quote, shorten


def test_short_text_is_kept_whole() -> None:
    assert shorten("unknown tag 'go'") == "unknown tag 'go'"


def test_a_long_text_is_cut_with_its_original_length() -> None:
    assert shorten("y" * 300, 50) == "y" * 50 + "... (300 characters)"


def test_a_huge_quoted_value_inside_a_message_is_cut_and_the_rest_kept() -> None:
    text = shorten(f"unknown vehicle {'x' * 100_000!r} (known: rami_poc)", 1000)
    assert text == f"unknown vehicle '{'x' * QUOTE_LIMIT}...' (100,000 characters) (known: rami_poc)"


def test_a_huge_unquoted_run_is_cut() -> None:
    assert shorten("path " + "a" * 5000 + " missing", 1000) == f"path {'a' * QUOTE_LIMIT}... (5,000 characters) missing"


def test_spec_errors_clip_every_part_with_the_same_helper() -> None:
    error = SpecError("x" * 5000, file="f" * 5000 + ".yaml", line=3, field="a." * 3000, hint="h" * 5000)
    assert len(str(error)) < 1000
    assert str(error).startswith("f" * QUOTE_LIMIT + "... (5,005 characters):3: ")


def test_quote_reprs_and_cuts_a_value() -> None:
    assert quote("go") == "'go'"
    assert quote("z" * 1000) == repr("z" * QUOTE_LIMIT) + "... (1,000 characters)"
