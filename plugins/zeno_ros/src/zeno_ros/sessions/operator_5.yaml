# Operator 5: conversational, long sentences.
name: operator_5
style: conversational
confirm: "exactly, do it"
decline_repeat: "no, skip it"
corrections:
  reach_goal: "no, I meant the waypoint the UAV sent us"
  cross_gate: "no, I meant going through the gate"
  map_buoys: "no, I meant a map of where the buoys are"
  buoy_moves: "no, I meant turning around each buoy"
  pipeline: "no, we cannot do that one, skip it"
  stop: "no, I meant stop the vehicle"
sessions:
  set1_training:
    - {task: reach_goal, command: travel to the received goal}
    - {task: cross_gate, command: pass between the gate buoys}
    - {task: map_buoys, command: locate every buoy in the area}
    - {task: buoy_moves, command: make the move for each coloured buoy}
  set2_test:
    - {task: reach_goal, command: navigate toward the communicated target location and hold position once there}
    - {task: cross_gate, command: complete gate traversal by passing through the yellow signal channel}
    - {task: map_buoys, command: "could you build the chart of that buoy region for me, with all detected buoys"}
    - {task: buoy_moves, command: "the buoys must each be circled, start with whichever is known"}
  set3_order:
    - {task: reach_goal, command: steer to the waypoint that marks the start of the competition course}
    - {task: buoy_moves, command: make the vehicle turn around every buoy it has to react to}
    - {task: cross_gate, command: transit authorization requires passage through both gate reference positions}
    - {task: map_buoys, command: map the coloured buoy area so that the judges get every buoy position}
    - {task: pipeline, command: follow and inspect the pipe while identifying the coloured markers along it}
    - {task: stop, command: "interrupt the mission in progress at once"}
