# No pipeline structure and no main pipe: the TBM-2 searches fail; the UAV sends no waypoint either.
description: TBM-1 gate and buoys only; no waypoint, no pipeline, no main pipe.
receiver:
  waypoint: null
gate:
  buoys:
    - [30.0, 3.0, 1.5]
buoy_area:
  objects:
    - {colour: yellow, position: [45.0, 2.0, 1.0]}
pipelines:
  given_id: 7
  structures: []
main_pipe: null
