"""RAMI's training phrasings: the writers' text, filtered, and enough of it for every request group."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from mmframework.dataset.devsets import command_key, held_out_commands
from mmframework.dataset.phrasings import build_phrasings
from mmframework.plugins import make_host
from mmframework.spec.mirrors import training_variations


def _no_embedding(texts: list[str]) -> npt.NDArray[np.float32]:
    # Zero vectors: nothing is near anything, so only the mechanical filters drop.
    return np.zeros((len(texts), 4), dtype=np.float32)


def test_the_phrasings_file_is_the_writers_text_through_the_filters() -> None:
    spec = make_host().load_vehicle("rami_poc")
    mechanical = build_phrasings(spec, embed=_no_embedding)  # type: ignore[arg-type]
    for group, texts in spec.dataset.phrasings.items():
        kept = mechanical.kept[group]
        assert set(texts) <= set(kept)
        assert list(texts) == [t for t in kept if t in set(texts)]  # in the writers' order
    dropped_near = sum(len(mechanical.kept[g]) - len(t) for g, t in spec.dataset.phrasings.items())
    assert dropped_near < 0.05 * sum(len(t) for t in mechanical.kept.values())


def test_every_group_has_150_writers_phrasings_and_800_refusals_none_held_out() -> None:
    spec = make_host().load_vehicle("rami_poc")
    phrasings = spec.dataset.phrasings
    assert set(phrasings) == set(spec.dataset.requests)
    assert min(len(v) for g, v in phrasings.items() if g != "out_of_domain") >= 145
    assert min(len(v) for v in training_variations(spec).values()) >= 150
    assert len(training_variations(spec)["out_of_domain"]) >= 800
    held_out = {command_key(c) for c in held_out_commands(spec)}
    held_out |= {command_key(t) for g in spec.dataset.requests.values() for t in g.test}
    assert not held_out & {command_key(t) for texts in phrasings.values() for t in texts}
