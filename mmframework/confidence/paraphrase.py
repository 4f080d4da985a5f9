"""Command paraphrasers: the variants that Observed Consistency and Self-reflection Certainty re-plan.

Two are built in and registered through the ``register_paraphrasers`` hook:

* ``lexical`` (default) works with any backend: synonym swaps from ``confidence.synonyms``, filler
  words added, dropped or moved (``confidence.fillers``), words of longer commands left out
  (``confidence.word_dropout``; never a keyword, a negation or a quantity), and, only above ``HIGH_TEMPERATURE``,
  another training variation of the same dataset request group (for a command that is itself a
  training variation; test variations are never looked up) or swapped neighbouring words.
  The temperature scales how likely each edit is, so variants stray further as it rises.
  Below ``HIGH_TEMPERATURE`` an edit that adds or drops a keyword-filter keyword is undone,
  so a variant's prompt selects the same memory fields as the original command.
* ``model`` asks an instruction-tuned planner (e.g. FLAN-T5) to paraphrase, sampling at the
  temperature; variants that break the keyword rule fall back to the original command.

Both are deterministic for a given seed.
"""

from __future__ import annotations

import random
import re
from collections.abc import Callable, Sequence
from functools import lru_cache
from typing import TYPE_CHECKING, ClassVar, Protocol, runtime_checkable

from mmframework.memory import keyword_in
from mmframework.spec.mirrors import training_variations

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.planner.backend import PlannerModel
    from mmframework.spec.models import VehicleSpec

HIGH_TEMPERATURE = 1.0
"""Above this temperature a variant may change keywords or swap in another request variation."""

MAX_RETRIES = 4
"""Extra draws per variant to avoid repeating an earlier variant."""

MIN_DROPOUT_WORDS = 5
"""Commands shorter than this keep all their words: each word of a short command carries its meaning."""

NEVER_DROPPED = frozenset(
    {"not", "no", "nor", "never", "don't", "dont", "do", "does", "without", "but", "yet", "only", "except"}
    | {"unless", "both", "all", "every", "each", "none", "one", "two", "three", "four", "five"}
    | {"first", "second", "third", "last", "then", "after", "before", "and", "or"}
)
"""Words whose loss can flip a command's meaning ("do not go through", "both buoys", "then surface")."""

DEFAULT_PARAPHRASE_PROMPT = "Paraphrase the following command, keeping its meaning: {command}"


@runtime_checkable
class Paraphraser(Protocol):
    """Something that turns a command into ``n`` variants with the same meaning."""

    def paraphrase(self, command: str, n: int, *, temperature: float, seed: int) -> list[str]:
        """``n`` variants of ``command``; higher ``temperature`` strays further; same seed, same variants."""
        ...


def normalise_command(text: str) -> str:
    """Whitespace collapsed, ends stripped."""
    return " ".join(text.split())


@lru_cache(maxsize=512)
def _phrase_pattern(phrase: str) -> re.Pattern[str]:
    words = [re.escape(w) for w in phrase.split()]
    return re.compile(r"(?<![\w])" + r"\s+".join(words) + r"(?![\w])", re.IGNORECASE)


def filter_keywords(spec: VehicleSpec) -> tuple[str, ...]:
    """Every keyword of the spec's keyword filter, in spec order, without repeats."""
    seen: dict[str, None] = {}
    for words in spec.keyword_filters.fields.values():
        for word in words:
            seen.setdefault(word.lower(), None)
    return tuple(seen)


_WORDS = re.compile(r"\w+")


class KeywordSet:
    """The keyword-filter keywords, indexed for fast "which occur in this command" checks."""

    def __init__(self, keywords: Sequence[str]) -> None:
        self.keywords = tuple(keywords)
        self._words = [(k, frozenset(_WORDS.findall(k.lower()))) for k in self.keywords]

    def present(self, command: str) -> frozenset[str]:
        """The keywords that occur in ``command`` as whole words."""
        # A cheap word-set test first: most keywords share no word with the command.
        words = set(_WORDS.findall(command.lower()))
        return frozenset(k for k, needed in self._words if needed <= words and keyword_in(command, k))


def keywords_present(command: str, keywords: Sequence[str]) -> frozenset[str]:
    """The keywords that occur in ``command`` as whole words."""
    return KeywordSet(keywords).present(command)


class LexicalParaphraser:
    """The default paraphraser: rule-based, fast, deterministic under a seed (see the module docstring).

    Args:
        spec: The vehicle spec (synonyms, fillers, keyword filter, dataset request variations).
    """

    _cache: ClassVar[dict[int, tuple[VehicleSpec, LexicalParaphraser]]] = {}

    def __init__(self, spec: VehicleSpec) -> None:
        self.keywords = KeywordSet(filter_keywords(spec))
        self.fillers = tuple(normalise_command(f).lower() for f in spec.confidence.fillers if f.strip())
        self.word_dropout = spec.confidence.word_dropout
        keyword_words = {w for k in self.keywords.keywords for w in _WORDS.findall(k.lower())}
        self.protected = NEVER_DROPPED | keyword_words | {w.lower() for w in spec.confidence.protected_words}
        groups: dict[str, set[str]] = {}
        for phrase, alternatives in spec.confidence.synonyms.items():
            members = {normalise_command(p).lower() for p in (phrase, *alternatives) if p.strip()}
            for member in members:
                groups.setdefault(member, set()).update(members - {member})
        # Longest phrases first so "pass through" wins over "pass".
        self.synonyms = {k: tuple(sorted(v)) for k, v in sorted(groups.items(), key=lambda kv: -len(kv[0]))}
        # Only training variations: knowing a test command's request group would leak its label into
        # OC (a swap to a training variation of the right request flags exactly the wrong plans).
        # The mirrored ones (dataset.mirrors) are training variations of their request too.
        self.request_of: dict[str, tuple[str, ...]] = {}
        for variations in training_variations(spec).values():
            train = tuple(normalise_command(v) for v in variations)
            for text in train:
                self.request_of.setdefault(text.lower(), train)

    @classmethod
    def for_spec(cls, spec: VehicleSpec) -> LexicalParaphraser:
        """A paraphraser of ``spec``, reused while the same spec object is alive (building one costs ms)."""
        hit = cls._cache.get(id(spec))
        if hit is not None and hit[0] is spec:
            return hit[1]
        if len(cls._cache) >= 8:
            cls._cache.pop(next(iter(cls._cache)))
        made = cls(spec)
        cls._cache[id(spec)] = (spec, made)
        return made

    def paraphrase(self, command: str, n: int, *, temperature: float, seed: int) -> list[str]:
        """``n`` variants; see ``Paraphraser.paraphrase``."""
        original = normalise_command(command)
        if n <= 0:
            return []
        if temperature <= 0:
            return [original] * n
        rng = random.Random(f"lexical:{seed}:{temperature!r}:{original.lower()}")
        variants: list[str] = []
        for _ in range(n):
            variant = self._variant(original, temperature, rng)
            for _retry in range(MAX_RETRIES):
                if variant.lower() != original.lower() and variant not in variants:
                    break
                variant = self._variant(original, temperature, rng)
            variants.append(variant)
        return variants

    # ------------------------------------------------------------------ edits

    def _variant(self, original: str, temperature: float, rng: random.Random) -> str:
        keep = self.keywords.present(original) if temperature <= HIGH_TEMPERATURE else None
        text = original
        if temperature > HIGH_TEMPERATURE:
            text = self._swap_request(text, temperature, rng)
        for edit in (self._synonyms, self._fillers, self._word_order, self._dropout):
            candidate = normalise_command(edit(text, temperature, rng))
            if keep is not None and self.keywords.present(candidate) != keep:
                continue  # undo: the variant would select a different context
            text = candidate
        return text

    def _swap_request(self, text: str, temperature: float, rng: random.Random) -> str:
        train = self.request_of.get(text.lower())
        others = [v for v in train or () if v.lower() != text.lower()]
        if others and rng.random() < min(1.0, temperature - HIGH_TEMPERATURE):
            return rng.choice(others)
        return text

    def _synonyms(self, text: str, temperature: float, rng: random.Random) -> str:
        chance = min(1.0, 0.8 * temperature)
        replaced: list[tuple[int, int]] = []
        for phrase, alternatives in self.synonyms.items():
            match = _phrase_pattern(phrase).search(text)
            if match is None or any(match.start() < e and s < match.end() for s, e in replaced):
                continue
            if rng.random() >= chance:
                continue
            new = rng.choice(alternatives)
            text = text[: match.start()] + new + text[match.end() :]
            shift = len(new) - (match.end() - match.start())
            replaced = [
                (s + shift if s >= match.end() else s, e + shift if e >= match.end() else e) for s, e in replaced
            ]
            replaced.append((match.start(), match.start() + len(new)))
        return text

    def _fillers(self, text: str, temperature: float, rng: random.Random) -> str:
        if not self.fillers or rng.random() >= min(1.0, 0.6 * temperature):
            return text
        present = [f for f in self.fillers if _phrase_pattern(f).search(text)]
        if present and rng.random() < 0.5:
            return _phrase_pattern(rng.choice(present)).sub("", text, count=1)
        filler = rng.choice(self.fillers)
        return f"{filler} {text}" if rng.random() < 0.5 else f"{text} {filler}"

    def _word_order(self, text: str, temperature: float, rng: random.Random) -> str:
        words = text.split()
        # A leading filler moves to the end ("please X" -> "X please"), or back: same meaning.
        for filler in self.fillers:
            size = len(filler.split())
            if len(words) > size and rng.random() < 0.4 * min(1.0, temperature):
                if " ".join(words[:size]).lower() == filler:
                    return " ".join(words[size:] + words[:size])
                if " ".join(words[-size:]).lower() == filler:
                    return " ".join(words[-size:] + words[:-size])
        # Swapping neighbours can change the meaning, so only a hot sampler does it.
        if temperature > HIGH_TEMPERATURE and len(words) > 2 and rng.random() < min(1.0, temperature - 1.0):
            i = rng.randrange(len(words) - 1)
            words[i], words[i + 1] = words[i + 1], words[i]
        return " ".join(words)

    def _dropout(self, text: str, temperature: float, rng: random.Random) -> str:
        # Leaving words out moves a sentence embedding further than a synonym does, so a plan that
        # hangs on one word of a long command shows it (docs/confidence.md: OC AUROC with and without).
        words = text.split()
        chance = min(0.9, self.word_dropout * temperature)
        if chance <= 0 or len(words) < MIN_DROPOUT_WORDS:
            return text
        kept = [w for w in words if self._protected(w) or rng.random() >= chance]
        return " ".join(kept) if len(kept) >= MIN_DROPOUT_WORDS - 2 else text

    def _protected(self, word: str) -> bool:
        bare = word.lower().strip(",.;:!?\"'()")
        return bare in self.protected or any(ch.isdigit() for ch in bare)


class ModelParaphraser:
    """Paraphrases by sampling the planner itself; for instruction-tuned backends such as FLAN-T5.

    Costs one extra ``generate`` call per variant set (all ``n`` variants in one batch).

    Args:
        spec: The vehicle spec (keyword filter, paraphrase prompt template).
        planner: The loaded planner model.
        prompt_for: Builds the paraphrase prompt of a command; default: ``paraphrase_prompt_for(spec)``.
    """

    def __init__(
        self, spec: VehicleSpec, planner: PlannerModel, prompt_for: Callable[[str], str] | None = None
    ) -> None:
        self.keywords = KeywordSet(filter_keywords(spec))
        self.planner = planner
        self.prompt_for = prompt_for or paraphrase_prompt_for(spec)

    def paraphrase(self, command: str, n: int, *, temperature: float, seed: int) -> list[str]:
        """``n`` sampled variants; see ``Paraphraser.paraphrase``."""
        original = normalise_command(command)
        if n <= 0:
            return []
        prompt = self.prompt_for(original)
        outputs = self.planner.generate([prompt] * n, constraint=None, temperature=temperature, seed=seed)
        keep = self.keywords.present(original)
        variants = []
        for out in outputs:
            text = normalise_command(out)
            if not text or (temperature <= HIGH_TEMPERATURE and self.keywords.present(text) != keep):
                text = original
            variants.append(text)
        return variants


def paraphrase_prompt_for(spec: VehicleSpec) -> Callable[[str], str]:
    """The prompt builders' paraphrase prompt when they offer one, else ``DEFAULT_PARAPHRASE_PROMPT``."""
    try:
        from mmframework import prompts
    except ImportError:  # pragma: no cover - the prompts package is part of mmframework
        prompts = None  # type: ignore[assignment]
    builder = getattr(prompts, "paraphrase_prompt", None)
    if builder is not None:
        return lambda command: str(builder(command, spec=spec))
    return lambda command: DEFAULT_PARAPHRASE_PROMPT.format(command=command)


def make_paraphraser(vehicle: Vehicle, planner: PlannerModel | None) -> Paraphraser:
    """The paraphraser named by ``spec.confidence.paraphraser``, built by its registered factory.

    Raises:
        MmfError: If no plugin registers that name (the message lists the known ones).
    """
    from mmframework.errors import MmfError

    spec = vehicle.spec
    name = spec.confidence.paraphraser
    factory = vehicle.paraphrasers.get(name)
    if factory is None:
        known = ", ".join(sorted(vehicle.paraphrasers)) or "none"
        raise MmfError(f"unknown paraphraser {name!r} (known: {known})")
    paraphraser: Paraphraser = factory(spec, planner)
    return paraphraser


__all__ = [
    "DEFAULT_PARAPHRASE_PROMPT",
    "HIGH_TEMPERATURE",
    "KeywordSet",
    "LexicalParaphraser",
    "ModelParaphraser",
    "Paraphraser",
    "filter_keywords",
    "keywords_present",
    "make_paraphraser",
    "normalise_command",
    "paraphrase_prompt_for",
]
