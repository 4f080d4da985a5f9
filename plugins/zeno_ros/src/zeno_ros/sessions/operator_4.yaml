# Operator 4: technical, mission-report style.
name: operator_4
style: technical
confirm: affirmative
decline_repeat: not needed, skip
corrections:
  reach_goal: "negative: the received waypoint"
  cross_gate: "negative: gate transit"
  map_buoys: "negative: buoy map only"
  buoy_moves: "negative: buoy reactions"
  pipeline: "negative: skip"
  stop: "negative: stop"
sessions:
  set1_training:
    - {task: reach_goal, command: reach the goal we received}
    - {task: cross_gate, command: go through the gate}
    - {task: map_buoys, command: produce a geo-localized map of the buoys}
    - {task: buoy_moves, command: react to the buoys in the specified mode}
  set2_test:
    - {task: reach_goal, command: "the drone has shared the location of a waypoint, reach it in autonomous navigation"}
    - {task: cross_gate, command: cross the gate boundary defined by the positioned anchors}
    - {task: map_buoys, command: provide a geo-localized map with the buoy positions of the coloured buoy area}
    - {task: buoy_moves, command: "perform the turning manoeuvre next to every buoy, one colour after the other"}
  set3_order:
    - {task: map_buoys, command: establish a verified map of the buoys scattered in the competition area}
    - {task: buoy_moves, command: "buoy reactions: all colours, standard plan"}
    - {task: cross_gate, command: establish gate clearance by transiting through the complete signal perimeter}
    - {task: reach_goal, command: "reach the position defined by the target coordinates, ignoring any floating debris"}
    - {task: pipeline, command: "detect, localize and determine the dimensions of the red marker on the damaged pipe"}
    - {task: stop, command: "abort: stop the running mission"}
