"""A vehicle-neutral picture of a world's current state: simple shapes with coordinates, colours and labels.

A plugin returns a ``Scene`` from its ``describe_scene`` hook. The web console (``mmf serve``) draws it as SVG
and ``mmf run --plot`` draws it with matplotlib (``mmframework.scene.plot``); neither knows any vehicle. The
frame is a plane with x to the right and y up (east and north for a map; any logical layout otherwise).
Colours are CSS colour strings (``#1d3b53``, ``red``).
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

Point = tuple[float, float]
"""(x, y): x to the right, y up."""


class _Shape(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    label: str | None = Field(None, description="Shown beside the shape or as its tooltip.")
    legend: str | None = Field(None, description="Legend entry; shapes with the same entry share one line.")
    colour: str = Field("#ffffff", description="Stroke (outline) colour.")
    width: float = Field(1.0, ge=0, description="Stroke width, in pixels at the default zoom.")
    dashed: bool = Field(False, description="Draw the stroke dashed.")
    layer: int = Field(0, description="Higher layers are drawn on top.")


class Polygon(_Shape):
    """A closed area, e.g. a safe area or a rectangle of a logical view."""

    kind: Literal["polygon"] = "polygon"
    points: list[Point] = Field(min_length=3, description="Vertices in order.")
    fill: str | None = Field(None, description="Fill colour; null for an outline only.")


class Line(_Shape):
    """An open polyline, e.g. a track or a gate."""

    kind: Literal["line"] = "line"
    points: list[Point] = Field(min_length=2, description="Points in order.")


class Circle(_Shape):
    """A circle of a radius in scene units, e.g. a survey area."""

    kind: Literal["circle"] = "circle"
    center: Point = Field(description="Centre.")
    radius: float = Field(gt=0, description="Radius in scene units.")
    fill: str | None = Field(None, description="Fill colour; null for an outline only.")


class Marker(_Shape):
    """A symbol of a fixed size on screen, e.g. a buoy, a goal or the vehicle."""

    kind: Literal["marker"] = "marker"
    at: Point = Field(description="Position.")
    symbol: Literal["dot", "diamond", "square", "arrow"] = Field("dot", description="Symbol drawn.")
    fill: str = Field("#ffffff", description="Fill colour.")
    size: float = Field(8.0, gt=0, description="Size in pixels at the default zoom.")
    heading: float | None = Field(
        None, description="For arrows: direction in degrees, counter-clockwise from the x axis."
    )


class Text(_Shape):
    """A text at a position (its ``label`` is the text)."""

    kind: Literal["text"] = "text"
    at: Point = Field(description="Where the text starts.")
    size: float = Field(12.0, gt=0, description="Font size in pixels at the default zoom.")


Shape = Annotated[Polygon | Line | Circle | Marker | Text, Field(discriminator="kind")]


class Scene(BaseModel):
    """What a vehicle's world looks like now."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    title: str = Field("", description="Shown above the drawing.")
    background: str = Field("#1d3b53", description="Background colour.")
    bounds: tuple[float, float, float, float] | None = Field(
        None, description="(x_min, y_min, x_max, y_max) to show; null fits every shape."
    )
    x_label: str = Field("", description="Axis label along x (e.g. 'east (m)').")
    y_label: str = Field("", description="Axis label along y.")
    grid: float | None = Field(None, gt=0, description="Grid spacing in scene units; null draws no grid.")
    shapes: list[Shape] = Field(default_factory=list, description="Drawn in order of layer, then of the list.")

    def to_json_dict(self) -> dict[str, Any]:
        """The JSON form the web console receives."""
        return self.model_dump(mode="json")

    def extent(self) -> tuple[float, float, float, float]:
        """``bounds``, or the box around every shape (a unit box when there is none)."""
        if self.bounds is not None:
            return self.bounds
        xs: list[float] = []
        ys: list[float] = []
        for shape in self.shapes:
            if isinstance(shape, Polygon | Line):
                xs += [p[0] for p in shape.points]
                ys += [p[1] for p in shape.points]
            elif isinstance(shape, Circle):
                xs += [shape.center[0] - shape.radius, shape.center[0] + shape.radius]
                ys += [shape.center[1] - shape.radius, shape.center[1] + shape.radius]
            else:
                xs.append(shape.at[0])
                ys.append(shape.at[1])
        if not xs:
            return (0.0, 0.0, 1.0, 1.0)
        pad = 0.05 * max(max(xs) - min(xs), max(ys) - min(ys), 1.0)
        return (min(xs) - pad, min(ys) - pad, max(xs) + pad, max(ys) + pad)


__all__ = ["Circle", "Line", "Marker", "Point", "Polygon", "Scene", "Shape", "Text"]
