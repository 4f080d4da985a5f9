# Poor visibility and a noisy link: sweeps miss objects half of the time and the first two waypoint
# messages are lost, so the retry decorators of the subtrees have something to recover from. The given
# pipeline's valve is stuck and its ring cannot be pulled out.
description: Transient misses, lost messages, a stuck valve and a stuck ring.
sensor_noise: 0.5
detection_probability: 0.5
receiver:
  waypoint: [20.0, 5.0, 3.0]
  lost_messages: 2
gate:
  buoys:
    - [30.0, 3.0, 1.5]
    - [30.0, 7.0, 1.5]
buoy_area:
  objects:
    - {colour: red, position: [45.0, 2.0, 1.0]}
pipelines:
  given_id: 7
  structures:
    - id: 7
      position: [65.0, 12.0, 6.0]
      left:
        damage: {width_cm: 8.0, height_cm: 3.0}
      valve_stuck: true
      ring_stuck: true
main_pipe:
  start: [40.0, -20.0, 7.0]
  end: [40.0, -12.0, 7.0]
  markers: []
