"""Mirrored command variations: a phrasing of one request, with words swapped, as a phrasing of another.

Requests can be symmetric: Zeno's four quadrant surveys differ only by compass words, so "cover every part
of the top-right quarter, not just its centre", written for the NE survey, is with east and west swapped a
NW survey request. A spec declares such symmetries in ``dataset.mirrors``; each one gives every request of
a pair the other's train variations, mirrored. Without them a phrasing written for one quadrant teaches
the model nothing about the other three, and the test set then finds the gaps.

Only train variations are mirrored, and a mirrored text that equals any test variation is dropped, so the
test set stays unseen. A phrasing that names a landmark (``unless``: the gate lies in one quadrant) is not
mirrored, nor one in which no word changed.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from mmframework.spec.models import RequestMirror, VehicleSpec


def training_variations(spec: VehicleSpec) -> dict[str, tuple[str, ...]]:
    """Every request group's train variations: the spec's own, its ``phrasings``, then the mirrored ones in order.

    A phrasing equal to a train or test variation is left out (the dataset file of phrasings is filtered for
    that already; this keeps a hand-edited one honest).
    """
    held_out = {_key(text) for group in spec.dataset.requests.values() for text in group.test}
    variations: dict[str, list[str]] = {}
    for name, group in spec.dataset.requests.items():
        own = {_key(text) for text in group.train}
        extra = [t for t in dict.fromkeys(spec.dataset.phrasings.get(name, ())) if _key(t) not in own | held_out]
        variations[name] = [*group.train, *extra]
    for mirror in spec.dataset.mirrors:
        pairs = {**{b: a for a, b in mirror.requests.items()}, **mirror.requests}
        # Mirror the lists as they were before this mirror, so its output is not mirrored back.
        before = {name: list(variations[name]) for name in pairs}
        swap = WordSwap(mirror)
        for source, image in pairs.items():
            known = {_key(text) for text in variations[image]} | held_out
            for text in before[source]:
                mirrored = swap(text)
                if mirrored is not None and _key(mirrored) not in known:
                    variations[image].append(mirrored)
                    known.add(_key(mirrored))
    return {name: tuple(texts) for name, texts in variations.items()}


def mirror_images(spec: VehicleSpec, request: str, text: str) -> list[tuple[str, str]]:
    """What the spec's mirrors make of ``text`` written for ``request``: (request, text) pairs, in mirror order.

    A later mirror also mirrors the earlier ones' output, as ``training_variations`` does.
    """
    images: list[tuple[str, str]] = []
    current = [(request, text)]
    for mirror in spec.dataset.mirrors:
        pairs = {**{b: a for a, b in mirror.requests.items()}, **mirror.requests}
        swap = WordSwap(mirror)
        made = [(pairs[r], m) for r, t in current if r in pairs and (m := swap(t)) is not None]
        images += made
        current = current + made
    return images


class WordSwap:
    """One mirror's word swap: whole words, both ways, case kept (``NE`` -> ``NW``, ``East`` -> ``West``)."""

    def __init__(self, mirror: RequestMirror) -> None:
        self.images: dict[str, str] = {}
        for word, image in mirror.words.items():
            self.images.setdefault(image.lower(), word)
            self.images[word.lower()] = image
        self._words = _whole_words(self.images)
        # Landmark words also match as prefixes: "buoy" pins "buoys" too.
        self._pinned = (
            re.compile(r"\b(?:" + "|".join(map(re.escape, mirror.unless)) + ")", re.I) if mirror.unless else None
        )

    def __call__(self, text: str) -> str | None:
        """``text`` mirrored; None when it names a landmark or has no word to swap."""
        if self._pinned is not None and self._pinned.search(text):
            return None
        mirrored = self._words.sub(self._image, text)
        return None if mirrored == text else mirrored

    def _image(self, match: re.Match[str]) -> str:
        word = match.group(0)
        image = self.images[word.lower()]
        if len(word) > 1 and word.isupper():
            return image.upper()
        if word[0].isupper():
            return image[0].upper() + image[1:]
        return image


def _whole_words(words: dict[str, str]) -> re.Pattern[str]:
    # Longest first, so "northeastern" is not read as "northeast" + "ern".
    alternatives = sorted(words, key=len, reverse=True)
    return re.compile(r"\b(?:" + "|".join(map(re.escape, alternatives)) + r")\b", re.I)


def _key(text: str) -> str:
    # The same key as the paraphraser's ``normalise_command(text).lower()``; the confidence package is a
    # higher layer (docs/architecture.md), so it is not imported here.
    return " ".join(text.lower().split())
