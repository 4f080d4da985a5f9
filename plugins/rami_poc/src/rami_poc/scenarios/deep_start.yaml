# The vehicle starts 200 m down: at 0.5 m/s surfacing takes 400 s of mission time, longer than the
# surface subtree's timeout allows. The given pipeline exists but neither pipe is damaged.
description: A deep start (surfacing times out) and an undamaged pipeline.
vehicle:
  start: [0.0, 0.0, 200.0]
  ascent_rate: 0.5
receiver:
  waypoint: [20.0, 5.0, 3.0]
pipelines:
  given_id: 7
  structures:
    - id: 7
      position: [65.0, 12.0, 6.0]
