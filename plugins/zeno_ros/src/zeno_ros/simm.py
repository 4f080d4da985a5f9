"""The Set Info Mission Manager (SIMM) message: what the BT manager needs to start a mission (thesis 6.2)."""

from __future__ import annotations

from enum import IntEnum

from pydantic import BaseModel, ConfigDict, Field, model_validator


class MissionType(IntEnum):
    """The ``mission_tag`` field: which main tree a SIMM triggers, numbered as the thesis lists them."""

    GO_TO_WAYPOINT = 1
    PASS_THROUGH_GATE = 2
    SURVEY = 3
    STOP = 4
    FIND_BUOY = 5
    MAKE_MOVE = 6
    MAP_AREA = 7

    @property
    def subtree(self) -> str | None:
        """The ``behavior_trees`` entry run for this type; None for stop, which triggers no tree."""
        return _SUBTREES[self]

    @property
    def needs_color(self) -> bool:
        """Whether the mission acts on a buoy of a given colour."""
        return self in (MissionType.FIND_BUOY, MissionType.MAKE_MOVE)


_SUBTREES: dict[MissionType, str | None] = {
    MissionType.GO_TO_WAYPOINT: "go_to_waypoint",
    MissionType.PASS_THROUGH_GATE: "pass_through_gate",
    MissionType.SURVEY: "survey",
    MissionType.STOP: None,
    MissionType.FIND_BUOY: "find_buoy",
    MissionType.MAKE_MOVE: "make_move",
    MissionType.MAP_AREA: "map_area",
}


class SetInfoMissionManager(BaseModel):
    """One SIMM message, as configured under a name tag in ``missions.yaml``."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    mission_id: int = Field(0, ge=0, description="Mission id carried into the mission status.")
    mission_tag: MissionType = Field(
        description="Mission type: 1 goal, 2 gate, 3 survey, 4 stop, 5 find buoy, 6 make move, 7 map area."
    )
    latitude: float = Field(0.0, ge=-90, le=90, description="Goal or survey centre latitude, degrees.")
    longitude: float = Field(0.0, ge=-180, le=180, description="Goal or survey centre longitude, degrees.")
    depth: float = Field(0.0, ge=0, description="Depth, m (the 2D simulator runs at the surface).")
    yaw: float = Field(0.0, description="Final heading, degrees clockwise from north (with use_yaw).")
    radius: float = Field(2.0, gt=0, description="Survey radius, m.")
    use_yaw: bool = Field(False, description="A goal must also be reached with the given yaw.")
    use_spiral: bool = Field(False, description="Survey as a spiral from the centre, else a lawnmower.")
    color: str = Field("", pattern=r"^[a-z]*$", description="Target buoy colour (find buoy, make move).")
    description: str = Field("", description="What the mission does, for operators.")

    @model_validator(mode="after")
    def _color_when_needed(self) -> SetInfoMissionManager:
        if self.mission_tag.needs_color and not self.color:
            msg = f"mission_tag {int(self.mission_tag)} ({self.mission_tag.name.lower()}) needs a color"
            raise ValueError(msg)
        return self
