# The buoy area holds nothing: a survey succeeds but finds no potential buoys, so map area has nothing to map.
description: Default area with an empty buoy area.
receiver:
  waypoint: [20.0, 5.0, 3.0]
gate:
  buoys:
    - [30.0, 3.0, 1.5]
    - [30.0, 7.0, 1.5]
buoy_area:
  objects: []
pipelines:
  given_id: 7
  structures:
    - id: 7
      position: [65.0, 12.0, 6.0]
      left:
        damage: {width_cm: 10.0, height_cm: 5.0}
main_pipe:
  start: [40.0, -20.0, 7.0]
  end: [40.0, -12.0, 7.0]
