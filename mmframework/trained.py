"""A trained model as one bundle: its folder, the loaded planner model, its novelty index and its decision policy.

``mmf run``, ``mmf serve``, ``mmf plan``, ``mmf evaluate`` and ``mmf calibrate`` all load a model through
``load_trained``, so they find the same folder, the same index and the same fitted decision.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING

from mmframework.errors import MmfError

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.confidence.decision import DecisionPolicy
    from mmframework.confidence.novelty import NoveltyIndex
    from mmframework.planner.backend import PlannerModel
    from mmframework.spec.models import VehicleSpec


NoveltyLoader = Callable[[Path], "NoveltyIndex"]
"""Finds the novelty index of a model folder (default: the stored one; offline commands may rebuild it)."""


@dataclass(frozen=True)
class TrainedModel:
    """A loaded model and what its folder holds beside it.

    Attributes:
        spec: the spec the model is used with (its ``confidence.decision`` picks the policy).
        folder: the model folder in the store (or the one ``--adapter`` named).
        model: the loaded planner model.
        find_novelty: finds the similarity index of its training commands (``novelty``).
    """

    spec: VehicleSpec
    folder: Path
    model: PlannerModel
    find_novelty: NoveltyLoader = field(repr=False)

    @cached_property
    def novelty(self) -> NoveltyIndex:
        """The similarity index of its training commands, found when first asked for.

        Lazy so that an offline command which does not need it (``mmf evaluate --no-confidence`` without a
        novelty limit) does not rebuild it; ``load_trained``'s default finds the stored index at once.
        """
        return self.find_novelty(self.folder)

    @cached_property
    def policy(self) -> DecisionPolicy:
        """How its plans are decided: the spec's scheme, with the fit stored in the folder when it asks for one.

        Read when first asked for, so that ``mmf calibrate`` (which writes the fit) can load a model without one.

        Raises:
            MmfError: the spec asks for a fitted decision or novelty limit and the folder has none.
        """
        from mmframework.confidence.decision import policy_for

        return policy_for(self.spec, self.folder)


def load_trained(
    vehicle: Vehicle,
    *,
    adapter: Path | None = None,
    novelty: NoveltyLoader | None = None,
) -> TrainedModel:
    """The trained model of the vehicle's spec in the store (or the folder ``adapter``), loaded as one bundle.

    Args:
        vehicle: the vehicle (its spec and the model backends).
        adapter: a model folder instead of the store's newest model of this spec.
        novelty: how the folder's novelty index is found, when first asked for; default the stored index, found
            at once, which is an error to lack (the online side never builds a dataset).

    Raises:
        MmfError: no trained model (``mmf train`` first), or its folder has no novelty index.
    """
    from mmframework.confidence.novelty import stored_novelty_index
    from mmframework.store import find_adapter, load_planner

    spec = vehicle.spec
    model = load_planner(vehicle, adapter=adapter)
    folder = adapter or find_adapter(spec)
    if folder is None:  # load_planner found a folder, or raised; only a cache emptied in between gets here
        raise MmfError(f"no trained model for {spec.vehicle.name!r}: run `mmf train {spec.vehicle.name}`")
    if novelty is not None:
        return TrainedModel(spec, folder, model, novelty)
    # The online side finds its stored index now: a folder without one fails at start, not at the first command.
    index = stored_novelty_index(folder, spec.vehicle.name)
    return TrainedModel(spec, folder, model, lambda _folder: index)
