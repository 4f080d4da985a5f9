# Operator 2: polite requests.
name: operator_2
style: polite requests
confirm: confirmed
decline_repeat: no, leave it
corrections:
  reach_goal: "no, the goal we received"
  cross_gate: please cross the gate
  map_buoys: "no moves yet, only map the buoys"
  buoy_moves: "the map is done, now the moves around the buoys"
  pipeline: there is no pipeline mission
  stop: please just stop
sessions:
  set1_training:
    - {task: reach_goal, command: reach the waypoint from the UAV}
    - {task: cross_gate, command: pass through the gate}
    - {task: map_buoys, command: create a map of the buoy area}
    - {task: buoy_moves, command: detect the colour of each buoy and react}
  set2_test:
    - {task: reach_goal, command: "the destination has been broadcast by the surface team, proceed there without delay"}
    - {task: cross_gate, command: proceed through the gate aperture maintaining equidistant spacing from the flanking posts}
    - {task: map_buoys, command: put together a map of the zone where the buoys are expected to be}
    - {task: buoy_moves, command: determine the colours of each buoy within the area and execute actions in the designated response mode}
  set3_order:
    - {task: reach_goal, command: the mission requires arrival at the destination before anything else is attempted}
    - {task: map_buoys, command: cartography of the buoy area is required before the next phase}
    - {task: cross_gate, command: navigate the gate passage while maintaining proper clearance from the positioned guides}
    - {task: buoy_moves, command: "execute the reaction to the black, red and white buoys"}
    - {task: pipeline, command: could you parse that pipeline thing}
    - {task: stop, command: "I want the vehicle to stop whatever it is doing right now"}
