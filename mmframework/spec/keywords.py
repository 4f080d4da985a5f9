"""Keyword matching of the keyword filter: whole words, case ignored; a multi-word keyword spans any whitespace.

It sits in the spec layer because spec checks need it too (a filler that is a keyword would change the memory
a prompt shows); ``mmframework.memory`` selects the context fields with it.
"""

from __future__ import annotations

import re
from functools import lru_cache


@lru_cache(maxsize=1024)
def keyword_pattern(keyword: str) -> re.Pattern[str]:
    """The pattern of one keyword, for lower-cased text."""
    words = [re.escape(w) for w in keyword.lower().split()]
    return re.compile(r"(?<![\w])" + r"\s+".join(words) + r"(?![\w])")


def keyword_in(command: str, keyword: str) -> bool:
    """True when ``keyword`` appears in ``command`` as whole words, ignoring case."""
    return keyword_pattern(keyword).search(command.lower()) is not None


@lru_cache(maxsize=1024)
def any_keyword_pattern(keywords: tuple[str, ...]) -> re.Pattern[str]:
    """One alternation of several keywords (the dataset builder filters thousands of commands)."""
    return re.compile("|".join(f"(?:{keyword_pattern(k).pattern})" for k in keywords))


__all__ = ["any_keyword_pattern", "keyword_in", "keyword_pattern"]
