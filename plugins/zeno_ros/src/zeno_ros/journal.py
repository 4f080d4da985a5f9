"""What the world keeps of its missions: the missions dispatched and the marks they left, and their JSON forms.

The JSON forms are what ``ZenoWorld.snapshot`` saves, so that a resumed session (``mmf run --resume``)
plots the missions of the sessions before it.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any, Literal

from .sim.geodesy import NE
from .simm import SetInfoMissionManager

MissionState = Literal["RUNNING", "SUCCESS", "FAILURE", "ABORTED"]


@dataclass
class ActiveMission:
    """The mission being run: its tag, SIMM message, number in the queue and status.

    Attributes:
        tag: the name tag it was dispatched with.
        simm: its Set Info Mission Manager message.
        number: 1-based position in the current dispatch queue ("Mission 1 started.").
        started: simulated start time, s.
        status: RUNNING until it succeeds, fails or is aborted.
        reason: why it failed or was aborted (the last problem it reported).
        finished: simulated end time, s (None while running).
    """

    tag: str
    simm: SetInfoMissionManager
    number: int
    started: float
    status: MissionState = "RUNNING"
    reason: str = ""
    finished: float | None = None


@dataclass(frozen=True, slots=True)
class Mark:
    """Something a mission asked of the guidance, kept for plots.

    Attributes:
        kind: goal, survey, gate (crossing points) or move (points around a buoy).
        mission: the mission's tag.
        points: the waypoints.
        center: survey centre (survey only).
        radius: survey radius (survey only).
    """

    kind: Literal["goal", "survey", "gate", "move"]
    mission: str
    points: tuple[NE, ...]
    center: NE | None = None
    radius: float | None = None


def mission_to_json(mission: ActiveMission) -> dict[str, Any]:
    """``mission`` as JSON values (its SIMM message as the fields of ``missions.yaml``)."""
    return {**asdict(mission), "simm": mission.simm.model_dump(mode="json")}


def mission_from_json(item: dict[str, Any]) -> ActiveMission:
    """The mission ``mission_to_json`` wrote (the SIMM message validated again)."""
    return ActiveMission(**{**item, "simm": SetInfoMissionManager.model_validate(item["simm"])})


def mark_from_json(item: dict[str, Any]) -> Mark:
    """The mark ``dataclasses.asdict`` wrote as JSON."""
    center = item.get("center")
    return Mark(
        kind=item["kind"],
        mission=item["mission"],
        points=tuple(NE(**p) for p in item["points"]),
        center=NE(**center) if center is not None else None,
        radius=item.get("radius"),
    )
