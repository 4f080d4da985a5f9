"""Token-level tries that implement ``TagSequence`` and ``OneOf`` decoding constraints.

Works on integer token ids so both the word-level default backend and Hugging Face
tokenizers can use it. Torch-free.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from mmframework.planner.backend import OutputConstraint, TagSequence


@dataclass
class _Node:
    children: dict[int, _Node] = field(default_factory=dict)
    value: str | None = None  # set where a complete tag/option ends
    below: set[str] = field(default_factory=set)  # every value ending here or deeper


class TokenTrie:
    """Trie of token-id sequences, each mapped to its original string."""

    def __init__(self) -> None:
        self.root = _Node()

    def add(self, ids: Sequence[int], value: str) -> None:
        """Insert ``ids`` as the tokenisation of ``value``."""
        node = self.root
        node.below.add(value)
        for token in ids:
            node = node.children.setdefault(token, _Node())
            node.below.add(value)
        node.value = value


@dataclass
class ConstraintState:
    """Decoding progress of one sequence under a constraint."""

    node: _Node
    sep_pos: int = 0  # > 0 while inside a multi-token separator
    parts: list[str] = field(default_factory=list)
    done: bool = False


class TrieConstraint:
    """Allowed next tokens for a tag sequence (``repeat=True``) or a single option.

    Args:
        trie: Tokenised tags or options.
        eos_id: Token that ends the output.
        separator_ids: Tokens between two tags; required when ``repeat``.
        repeat: Allow several entries joined by the separator.
        max_repeat: With ``repeat``, how many times in a row one entry may appear
            (``None``: no limit). A model once emitted "move to waypoint" seven times.
    """

    def __init__(
        self,
        trie: TokenTrie,
        eos_id: int,
        separator_ids: Sequence[int] = (),
        *,
        repeat: bool,
        max_repeat: int | None = None,
    ) -> None:
        if repeat and not separator_ids:
            raise ValueError("a repeating constraint needs separator tokens")
        self.trie = trie
        self.eos_id = eos_id
        self.repeat = repeat
        self.separator = tuple(separator_ids)
        self.max_repeat = max_repeat

    @classmethod
    def for_spec(
        cls, trie: TokenTrie, eos_id: int, separator_ids: Sequence[int], spec: OutputConstraint
    ) -> TrieConstraint:
        """The constraint ``spec`` asks for over ``trie``: a repeating tag sequence or a single option."""
        if isinstance(spec, TagSequence):
            return cls(trie, eos_id, separator_ids, repeat=True, max_repeat=spec.max_repeat)
        return cls(trie, eos_id, separator_ids, repeat=False)

    def start(self) -> ConstraintState:
        """State before the first output token."""
        return ConstraintState(node=self.trie.root)

    def allowed(self, state: ConstraintState) -> list[int]:
        """Token ids allowed next; only ``eos_id`` once finished."""
        if state.done:
            return [self.eos_id]
        if state.sep_pos:
            return [self.separator[state.sep_pos]]
        banned = self._used_up(state.parts)
        node = state.node
        allowed = [t for t, child in node.children.items() if banned is None or child.below - {banned}]
        if node.value is not None and node.value != banned:
            allowed.append(self.eos_id)
            after = self._used_up([*state.parts, node.value])
            if self.repeat and (after is None or self.trie.root.below - {after}):
                allowed.append(self.separator[0])  # only when some entry may follow
        return allowed

    def _used_up(self, parts: Sequence[str]) -> str | None:
        """The entry that the last ``max_repeat`` finished entries all were, if any."""
        limit = self.max_repeat
        if limit is None or len(parts) < limit:
            return None
        last = parts[-limit:]
        return last[0] if all(part == last[0] for part in last) else None

    def advance(self, state: ConstraintState, token: int) -> None:
        """Consume ``token`` (must be allowed) and update ``state`` in place.

        Raises:
            ValueError: If ``token`` is not allowed in ``state``.
        """
        if state.done:
            return
        if state.sep_pos:
            if token != self.separator[state.sep_pos]:
                raise ValueError(f"token {token} is not allowed here")
            state.sep_pos += 1
            if state.sep_pos == len(self.separator):
                state.sep_pos = 0
                state.node = self.trie.root
            return
        node = state.node
        if token in node.children:
            state.node = node.children[token]
            return
        if node.value is not None and token == self.eos_id:
            state.parts.append(node.value)
            state.done = True
            return
        if node.value is not None and self.repeat and token == self.separator[0]:
            state.parts.append(node.value)
            if len(self.separator) == 1:
                state.node = self.trie.root
            else:
                state.sep_pos = 1
            return
        raise ValueError(f"token {token} is not allowed here")

    def text(self, state: ConstraintState, separator: str = ", ") -> str:
        """The output so far as the original strings, including an unfinished tag."""
        parts = list(state.parts)
        if not state.done and state.node.value is not None and not state.sep_pos:
            parts.append(state.node.value)
        return separator.join(parts)
