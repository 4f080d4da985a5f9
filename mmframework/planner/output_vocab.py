"""Word-level output vocabulary of the default planner; torch-free.

Word level (not tag level) on purpose: free decoding can then still invent tags
such as "map buoy area", so switching the constraint off stays meaningful and
invented tags can be counted.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from mmframework.planner.backend import OutputConstraint, TagSequence
from mmframework.planner.constraints import TokenTrie, TrieConstraint
from mmframework.planner.text_prep import output_words

PAD, BOS, EOS, UNK, SEP = "<pad>", "<bos>", "<eos>", "<unk>", ","
SPECIALS = (PAD, BOS, EOS, UNK, SEP)


class OutputVocab:
    """Maps output words to ids; ids 0-4 are pad, bos, eos, unk and ``","``.

    Args:
        words: Non-special words, in id order.
    """

    def __init__(self, words: Sequence[str]) -> None:
        self.tokens: list[str] = list(SPECIALS) + [w for w in words if w not in SPECIALS]
        self.ids = {t: i for i, t in enumerate(self.tokens)}
        self.pad_id, self.bos_id, self.eos_id, self.unk_id, self.sep_id = range(5)
        self._constraints: dict[OutputConstraint, TrieConstraint] = {}

    @classmethod
    def build(cls, texts: Iterable[str]) -> OutputVocab:
        """Vocabulary of every word in ``texts`` (tags, answers, targets), sorted."""
        words: set[str] = set()
        for text in texts:
            words.update(w for w in output_words(text) if w != SEP)
        return cls(sorted(words))

    def __len__(self) -> int:
        return len(self.tokens)

    def encode(self, text: str) -> list[int]:
        """Ids of ``text`` followed by EOS."""
        return [self.ids.get(w, self.unk_id) for w in output_words(text)] + [self.eos_id]

    def decode(self, ids: Iterable[int]) -> str:
        """Text of ``ids`` up to EOS; separators become ``", "``."""
        parts: list[list[str]] = [[]]
        for i in ids:
            if i == self.eos_id:
                break
            if i in (self.pad_id, self.bos_id):
                continue
            if i == self.sep_id:
                parts.append([])
            else:
                parts[-1].append(self.tokens[i])
        return ", ".join(" ".join(p) for p in parts if p)

    def constraint(self, spec: OutputConstraint) -> TrieConstraint:
        """Trie constraint for ``spec``; entries with unknown words are left out.

        Raises:
            ValueError: If no entry of ``spec`` is expressible in this vocabulary.
        """
        cached = self._constraints.get(spec)
        if cached is not None:
            return cached
        entries = spec.tags if isinstance(spec, TagSequence) else spec.options
        trie = TokenTrie()
        usable = 0
        for entry in entries:
            ids = self.encode(entry)[:-1]
            if ids and self.unk_id not in ids and self.sep_id not in ids:
                trie.add(ids, entry)
                usable += 1
        if usable == 0:
            raise ValueError(f"no entry of {spec!r} fits the output vocabulary")
        made = TrieConstraint.for_spec(trie, self.eos_id, (self.sep_id,), spec)
        self._constraints[spec] = made
        return made
