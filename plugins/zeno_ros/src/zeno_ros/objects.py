"""Mission objects: the buoys found so far, with where perception saw them (thesis 6.2)."""

from __future__ import annotations

from dataclasses import dataclass

from .sim.geodesy import NE


@dataclass(frozen=True, slots=True)
class FoundBuoy:
    """A recognised buoy.

    Attributes:
        id: the scenario's buoy id (ground truth, kept for tests and plots).
        color: its colour.
        position: where perception reported it, in the local frame.
        time: simulated time of recognition, s.
        mission: tag of the mission that found it.
    """

    id: str
    color: str
    position: NE
    time: float
    mission: str


class MissionObjects:
    """The record of buoys found, in the order they were found; one entry per buoy."""

    def __init__(self) -> None:
        """An empty record."""
        self._found: dict[str, FoundBuoy] = {}

    def add(self, buoy: FoundBuoy) -> bool:
        """Record ``buoy``; False when it was already known."""
        if buoy.id in self._found:
            return False
        self._found[buoy.id] = buoy
        return True

    @property
    def found(self) -> tuple[FoundBuoy, ...]:
        """Every buoy found, in order."""
        return tuple(self._found.values())

    def of_color(self, color: str) -> tuple[FoundBuoy, ...]:
        """The buoys of ``color`` found, in order."""
        return tuple(b for b in self._found.values() if b.color == color)

    def has(self, buoy_id: str) -> bool:
        """Whether the buoy with this id was found."""
        return buoy_id in self._found

    def colors(self) -> list[str]:
        """Colours found, each once, in first-found order (the memory's ``buoys_found``)."""
        return list(dict.fromkeys(b.color for b in self._found.values()))

    def keep_colors(self, colors: set[str]) -> list[str]:
        """Forget the buoys whose colour is not in ``colors``; returns the ids forgotten."""
        dropped = [k for k, b in self._found.items() if b.color not in colors]
        for key in dropped:
            del self._found[key]
        return dropped

    def clear(self) -> None:
        """Forget everything (a new session)."""
        self._found.clear()

    def __len__(self) -> int:
        return len(self._found)
