"""Noise for training commands: typos, casing, punctuation and fillers, as operators type them.

``dataset.augmentation`` declares it; the dataset builder passes a share of the training commands through
``CommandNoise`` (the test split never). Each deck of commands gets its own noise stream, drawn once from the
batch's stream, so the same spec and seed give the same noisy commands.

A keyword of the keyword filter is never edited, and no filler may be one (the spec check refuses it): the
filter chooses the memory the prompt shows from the command, so a typo in "valve" would show another context
than the plan was drawn for. Nor is a word of the spec's mirrors ("NE", "east"), nor one of ``protected_words``:
such words alone tell one request from another. Casing and punctuation cannot change the context (the filter
ignores case and matches whole words). At run time an operator's typo in a keyword shows the context of the
keywords that did match; the confidence check and the novelty limit see the rest.
"""

from __future__ import annotations

import random
import re
import string
from collections.abc import Collection

from mmframework.spec.keywords import keyword_pattern
from mmframework.spec.models import NoiseSpec

_WORD = re.compile(r"[A-Za-z]{4,}")
_NEIGHBOURS = {
    "a": "qwsz", "b": "vghn", "c": "xdfv", "d": "serfcx", "e": "wsdr", "f": "drtgvc", "g": "ftyhbv", "h": "gyujnb",
    "i": "ujko", "j": "huikmn", "k": "jiolm", "l": "kop", "m": "njk", "n": "bhjm", "o": "iklp", "p": "ol",
    "q": "wa", "r": "edft", "s": "awedxz", "t": "rfgy", "u": "yhji", "v": "cfgb", "w": "qase", "x": "zsdc",
    "y": "tghu", "z": "asx",
}  # fmt: skip


class CommandNoise:
    """Adds noise to a share of the commands it is given, from its own random stream.

    Args:
        settings: the spec's ``dataset.augmentation``.
        keywords: words never edited nor made by a typo: the keyword filter's keywords (when it is on), the
            mirrors' words and ``protected_words``.
        rng: the stream of this deck of commands.
    """

    def __init__(self, settings: NoiseSpec, keywords: Collection[str], rng: random.Random) -> None:
        self.settings = settings
        self.patterns = [keyword_pattern(k) for k in sorted(keywords)]
        self.rng = rng

    def __call__(self, command: str) -> str:
        """``command`` as drawn, or with noise (a ``share`` of the calls)."""
        s, rng = self.settings, self.rng
        if rng.random() >= s.share:
            return command
        noisy = command
        if rng.random() < s.typos:
            for _ in range(rng.choice((1, 1, 2))):
                edited = self._typo(noisy)
                # A typo may also make a keyword ("rings" -> "ring"): such a typo is not kept.
                if self._matched(edited) == self._matched(noisy):
                    noisy = edited
        if rng.random() < s.punctuation:
            noisy = self._punctuation(noisy)
        if s.fillers and rng.random() < s.filler_chance:
            filler = rng.choice(s.fillers)
            noisy = f"{filler} {noisy}" if rng.random() < 0.5 else f"{noisy} {filler}"
        if rng.random() < s.casing:
            noisy = rng.choice((str.lower, str.upper, str.capitalize))(noisy)
        if noisy == command:  # none drawn, or none changed a thing: a share of the commands is noisy
            edited = self._typo(noisy)
            noisy = edited if self._matched(edited) == self._matched(noisy) and edited != noisy else noisy + "!"
        return noisy

    def _matched(self, text: str) -> list[bool]:
        lower = text.lower()
        return [p.search(lower) is not None for p in self.patterns]

    def _protected(self, text: str) -> list[tuple[int, int]]:
        lower = text.lower()
        return [m.span() for p in self.patterns for m in p.finditer(lower)]

    def _typo(self, text: str) -> str:
        spans = self._protected(text)
        words = [m for m in _WORD.finditer(text) if not any(a < m.end() and m.start() < b for a, b in spans)]
        if not words:
            return text
        word = self.rng.choice(words)
        chars = list(word.group(0))
        i = self.rng.randrange(len(chars) - 1)
        kind = self.rng.choice(("swap", "drop", "double", "neighbour"))
        if kind == "swap":
            chars[i], chars[i + 1] = chars[i + 1], chars[i]
        elif kind == "drop":
            del chars[i]
        elif kind == "double":
            chars.insert(i, chars[i])
        else:
            near = _NEIGHBOURS.get(chars[i].lower())
            if near:
                chars[i] = self.rng.choice(near)
        return text[: word.start()] + "".join(chars) + text[word.end() :]

    def _punctuation(self, text: str) -> str:
        if any(c in string.punctuation for c in text) and self.rng.random() < 0.5:
            # Apostrophes and hyphens carry words ("don't", "north-east"); the rest goes.
            return " ".join(text.translate(str.maketrans("", "", ".,;:!?")).split())
        return text.rstrip() + self.rng.choice(("!", "?", "...", ".", " !!"))


__all__ = ["CommandNoise"]
