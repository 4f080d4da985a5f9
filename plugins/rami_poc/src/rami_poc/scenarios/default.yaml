# The RAMI 2025 area of thesis 5 (rule-book fig. 2, simplified): every object the PoC tasks need.
# Positions are NED (north, east, down) in metres from Start 1.
description: Every object in place; the given pipeline has a damaged pipe, a valve and a ring.
vehicle:
  start: [0.0, 0.0, 2.0]
  speed: 1.0
  ascent_rate: 0.5
sensor_noise: 0.2
detection_probability: 1.0
receiver:
  waypoint: [20.0, 5.0, 3.0]
  lost_messages: 0
gate:
  buoys:
    - [30.0, 3.0, 1.5]
    - [30.0, 7.0, 1.5]
buoy_area:
  objects:
    - {colour: red, position: [45.0, 2.0, 1.0]}
    - {colour: green, position: [48.0, 8.0, 1.0]}
    - {colour: blue, position: [52.0, 4.0, 1.0]}
    - {colour: null, position: [50.0, 11.0, 4.0]}   # a rock: a sonar contact that is no buoy
pipelines:
  given_id: 7
  structures:
    - id: 3
      position: [60.0, -10.0, 6.0]
    - id: 7
      position: [65.0, 12.0, 6.0]
      right:
        damage: {width_cm: 12.0, height_cm: 4.0}
main_pipe:
  start: [40.0, -20.0, 7.0]
  end: [40.0, -12.0, 7.0]
  markers:
    - {colour: red, at: 2.5}
    - {colour: green, at: 6.0}
