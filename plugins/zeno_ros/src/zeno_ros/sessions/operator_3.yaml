# Operator 3: describes the goal of each task, as the rule book does.
name: operator_3
style: rule-book paraphrases
confirm: yes, go ahead
decline_repeat: skip this
corrections:
  reach_goal: "the waypoint from the UAV, not a quadrant"
  cross_gate: the gate, pass between its yellow buoys
  map_buoys: "I want the buoy positions, no manoeuvres"
  buoy_moves: I want the manoeuvres around each buoy
  pipeline: "that is not possible, skip it"
  stop: stop everything
sessions:
  set1_training:
    - {task: reach_goal, command: go to the waypoint sent by the UAV}
    - {task: cross_gate, command: navigate through the gate}
    - {task: map_buoys, command: map the coloured buoys}
    - {task: buoy_moves, command: turn around each buoy}
  set2_test:
    - {task: reach_goal, command: I would like the vehicle positioned at the goal that the receiver is expected to provide}
    - {task: cross_gate, command: gate passage requires navigation through the defined reference channel}
    - {task: map_buoys, command: "mapping time: the buoy area, every buoy located"}
    - {task: buoy_moves, command: "go around each of the buoys as the rules prescribe for its colour"}
  set3_order:
    - {task: buoy_moves, command: carry out the colour-specific behaviour at each buoy of the field}
    - {task: reach_goal, command: compute a path to the goal point and follow it until it is reached}
    - {task: cross_gate, command: gate crossing protocol requires directional passage between both defined positions}
    - {task: map_buoys, command: "the area with the buoys must be mapped, locate each of them"}
    - {task: pipeline, command: look for the pipeline and tell me its length}
    - {task: stop, command: cancel the ongoing operation and keep the vehicle still}
