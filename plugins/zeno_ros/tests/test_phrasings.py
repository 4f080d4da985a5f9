"""Zeno's training phrasings: the writers' text, filtered, enough of it for every request group, and none joined.

Zeno's spec keeps its writers' text out of the dataset (``data.phrasings.requests: []``): with it, the trained
model confused the compass words its goals and surveys differ by (docs/porting-guide.md). The text stays checked, so
that a later trial can join it.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from mmframework.dataset.devsets import command_key, held_out_commands
from mmframework.dataset.phrasings import Phrasings, build_phrasings
from mmframework.plugins import make_host
from mmframework.spec.models import VehicleSpec


def _no_embedding(texts: list[str]) -> npt.NDArray[np.float32]:
    # Zero vectors: nothing is near anything, so only the mechanical filters drop.
    return np.zeros((len(texts), 4), dtype=np.float32)


def _every_group(spec: VehicleSpec) -> Phrasings:
    """The writers' text of every request group through the mechanical filters (the spec's group filter off)."""
    assert spec.data.phrasings is not None
    recipe = spec.data.phrasings.model_copy(update={"requests": None})
    whole = spec.model_copy(update={"data": spec.data.model_copy(update={"phrasings": recipe})})
    return build_phrasings(whole, embed=_no_embedding)  # type: ignore[arg-type]


def test_no_writers_phrasing_joins_the_dataset_and_the_file_is_the_build() -> None:
    spec = make_host().load_vehicle("zeno_ros")
    assert spec.data.phrasings is not None and spec.data.phrasings.requests == []
    assert dict(spec.dataset.phrasings) == {}
    assert build_phrasings(spec, embed=_no_embedding).kept == {}  # type: ignore[arg-type]


def test_every_group_has_150_writers_phrasings_and_800_refusals_none_held_out() -> None:
    spec = make_host().load_vehicle("zeno_ros")
    kept = _every_group(spec).kept
    # Every request group has writers' text but the repeat requests ("..._again"), which reuse their mission's.
    assert {g for g in spec.dataset.requests if g not in kept} == {g for g in spec.dataset.requests if "_again" in g}
    assert min(len(v) for g, v in kept.items() if g != "out_of_domain") >= 145
    assert len(kept["out_of_domain"]) >= 800
    held_out = {command_key(c) for c in held_out_commands(spec)}
    held_out |= {command_key(t) for g in spec.dataset.requests.values() for t in g.test}
    assert not held_out & {command_key(t) for texts in kept.values() for t in texts}
