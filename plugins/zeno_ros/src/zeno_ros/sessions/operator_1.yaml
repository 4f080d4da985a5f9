# Operator 1: short imperatives. Set 1 commands are training variations of vehicle.yaml, sets 2 and 3 its
# test variations (tests/test_experiment_sessions.py checks both), a different one for each operator.
name: operator_1
style: short imperatives
confirm: yes, that is correct
decline_repeat: no, skip it
corrections:
  reach_goal: "not a quadrant goal: the waypoint from the UAV"
  cross_gate: I want the gate crossed
  map_buoys: "I asked for the map of the buoy area, not the reactions"
  buoy_moves: "no, I want the reactions to each buoy"
  pipeline: "no, this cannot be done: skip it"
  stop: no, stop the vehicle
sessions:
  set1_training:
    - {task: reach_goal, command: go to the received goal}
    - {task: cross_gate, command: cross the gate}
    - {task: map_buoys, command: map the buoy area}
    - {task: buoy_moves, command: perform the moves for each buoy}
  set2_test:
    - {task: reach_goal, command: acquire the externally transmitted coordinates and then bring the vehicle to that exact spot}
    - {task: cross_gate, command: execute gate transit with both reference positions maintained in visual acquisition}
    - {task: map_buoys, command: "the buoy area needs to be charted in detail, with the position of every coloured buoy"}
    - {task: buoy_moves, command: detect the colors of each buoy and react in a specific mode}
  set3_order:
    - {task: cross_gate, command: the gate defines a specific transit corridor that must be followed exactly}
    - {task: reach_goal, command: "relocate the platform to the waypoint, whatever the current heading happens to be"}
    - {task: buoy_moves, command: "every coloured buoy calls for its own reaction, carry them all out"}
    - {task: map_buoys, command: "go over the buoy zone and record where each buoy of colour lies"}
    - {task: pipeline, command: survey the pipeline structure and determine the dimensions of the damage}
    - {task: stop, command: "the session is over, stop the vehicle and wait there"}
