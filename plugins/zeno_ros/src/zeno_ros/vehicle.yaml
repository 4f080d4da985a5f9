# yaml-language-server: $schema=../../../../schemas/vehicle.schema.json
vehicle:
  name: zeno_ros
  description: The Zeno AUV in a 2D simulator, with missions configured in missions.yaml (thesis section 6).
# The mission tags come from missions.yaml at every call (the extra_operations hook); each runs the
# behavior tree of its SIMM mission_tag. Only 'skip' is declared here.
operations_source: zeno_ros.missions
operations:
  - {tag: skip, description: does nothing; the request cannot be served}

# One tree per SIMM mission type (thesis 6.2). Each: start, the work, success; a failure anywhere falls
# through to 'mission failed', which logs "The mission failed." and keeps the tree failing.
behavior_trees:
  mission_failed:
    type: success_is_failure
    name: mission failed
    child: {type: behaviour, behaviour: zeno.report_failure, name: report failure}

  go_to_waypoint:
    type: selector
    children:
      - type: sequence
        name: reach the goal
        children:
          - {type: behaviour, behaviour: zeno.start_mission, params: {announce: Goal mission started.}}
          - {type: behaviour, behaviour: zeno.goto, name: go to goal}
          - {type: behaviour, behaviour: zeno.mission_succeeded}
      - {type: subtree, subtree: mission_failed}

  pass_through_gate:
    type: selector
    children:
      - type: sequence
        name: cross the gate
        children:
          - {type: behaviour, behaviour: zeno.start_mission, params: {announce: Gate mission started.}}
          - {type: behaviour, behaviour: zeno.survey, name: search first gate buoy, params: {find: yellow, count: 1}}
          - {type: behaviour, behaviour: zeno.buoy_found, name: first gate buoy found,
             params: {find: yellow, count: 1, missing: Mission FAILED - gate buoy NOT found}}
          - {type: behaviour, behaviour: zeno.survey, name: search second gate buoy,
             params: {find: yellow, count: 2, center: found, radius: 4.0, spiral: true}}
          - {type: behaviour, behaviour: zeno.buoy_found, name: second gate buoy found,
             params: {find: yellow, count: 2, missing: Mission FAILED - second gate buoy NOT found}}
          - {type: behaviour, behaviour: zeno.pass_gate, params: {clearance: 1.0}}
          - {type: behaviour, behaviour: zeno.mission_succeeded}
      - {type: subtree, subtree: mission_failed}

  survey:
    type: selector
    children:
      - type: sequence
        name: survey the area
        children:
          - {type: behaviour, behaviour: zeno.start_mission, params: {announce: Survey mission started.}}
          - {type: behaviour, behaviour: zeno.survey}
          - {type: behaviour, behaviour: zeno.mission_succeeded}
      - {type: subtree, subtree: mission_failed}

  find_buoy:
    type: selector
    children:
      - type: sequence
        name: find the buoy
        children:
          - {type: behaviour, behaviour: zeno.start_mission, params: {announce: Find buoy mission started.}}
          - {type: behaviour, behaviour: zeno.survey, name: search buoy, params: {find: target}}
          - {type: behaviour, behaviour: zeno.buoy_found, params: {find: target}}
          - {type: behaviour, behaviour: zeno.mission_succeeded}
      - {type: subtree, subtree: mission_failed}

  make_move:
    type: selector
    children:
      - type: sequence
        name: move around the buoy
        children:
          - {type: behaviour, behaviour: zeno.start_mission, params: {announce: Move mission started.}}
          - type: selector
            name: locate buoy
            children:
              - {type: behaviour, behaviour: zeno.check_buoy_memory, params: {find: target}}
              - {type: subtree, subtree: search_target_buoy}
          - {type: behaviour, behaviour: zeno.move_around_buoy, params: {find: target, distance: 1.5}}
          - {type: behaviour, behaviour: zeno.mission_succeeded}
      - {type: subtree, subtree: mission_failed}

  search_target_buoy:
    type: sequence
    name: find buoy
    children:
      - {type: behaviour, behaviour: zeno.survey, name: search buoy, params: {find: target}}
      - {type: behaviour, behaviour: zeno.buoy_found, params: {find: target}}

  map_area:
    type: selector
    children:
      - type: sequence
        name: map the area
        children:
          - {type: behaviour, behaviour: zeno.start_mission, params: {announce: Map area mission started.}}
          - {type: behaviour, behaviour: zeno.survey}
          - {type: behaviour, behaviour: zeno.area_mapped}
          - {type: behaviour, behaviour: zeno.mission_succeeded}
      - {type: subtree, subtree: mission_failed}

memory:
  - name: buoys_found
    type: list
    default: []
    render: "Buoys found so far: {{ value | join(', ') if value else 'none' }}"
    description: Colours of the buoys found so far (the mission objects).
  - name: completed_missions
    type: list
    default: []
    render: "Previous missions: {{ value | join(', ') if value else 'none' }}"
    description: Missions completed successfully so far.

# The thesis's field names (6.5, eq. 4 and 7): "Available missions", "Memory", "Mission '...' failed.",
# "Remaining missions were".
prompts:
  instruction: Generate a comma separated missions sequence from the available missions to satisfy the command
  clarification_instruction: >-
    Generate a comma separated missions sequence from the available missions to satisfy the command,
    paying attention to the clarification
  labels:
    operations: Available missions
    context: Memory
    task: Mission
    remaining: Remaining missions were

manager:
  completed_field: completed_missions

# The Zeno dataset of thesis 7.2: 17 output patterns (the tags of missions.yaml, with the 'make move A' and
# 'make move B' aliases standing for the three per-colour moves, plus skip), 100 training and 10 test
# examples each, 30% of them clarification prompts that confirm or correct. Besides the classic prompts,
# the plan-B batches hold the failure prompts of plan A (eq. 6, 7) and the "no" answers of the repeat
# prompt (6.5); the skip batch holds the "no" answers for missions that have no plan B.
#
# The memory rarely decides the plan here (thesis 7.2: "most of the time context is not used"), so the
# classic prompts are spread over the memory states a RAMI session goes through (&session_states).
dataset:
  examples_per_batch: 100
  clarification_ratio: 0.3
  validation_fraction: 0.2
  test_fraction: 0.1
  self_reflection_per_batch: 20
  seed: 13
  confirmations:
    - yes, that is correct
    - confirmed
    - yes, go ahead
    - correct, send it
    - that's right
    - exactly, do it
    - affirmative
    - yes, that is the mission I meant
  command_corrections:
    - "no, I meant: {{ command }}"
    - "wrong, my request was: {{ command }}"
    - "that is not what I asked. {{ command }}"
    - "no, that is another mission. {{ command }}"
  requests:
    survey_ne:
      train:
        - survey the NE quadrant
        - survey the north-east quadrant
        - survey the northeast quadrant
        - do a survey of the NE quadrant
        - scan the north-east quadrant
        - explore the northeast quadrant
        - sweep the NE quadrant
        - survey the north east area
        - perform a lawnmower survey of the northeast
        - map the NE quadrant
        - run a survey over the north-east sector
        - inspect the whole northeast quadrant
        - cover the NE quadrant with a survey
        - search the north-east quadrant
        - survey the top right quadrant
        - look around the northeast quadrant
      test:
        - "I'd like a complete lawnmower coverage of the sector lying north and east of the map centre"
        - sweep back and forth over the entire upper right portion of the field and report what you see
        - "the north-east quadrant has not been covered yet, run the survey pattern across all of it"
        - "go over every metre of the NE sector, not just its centre"
        - conduct an area survey in the quadrant where the gate is supposed to be
        - explore the north eastern part of the competition area systematically
        - systematic coverage is needed in the top-right quarter of the map
        - scan the northeast subarea from edge to edge with the sonar on
        - "survey request: quadrant NE, complete coverage"
        - could you inspect the full north-east quarter of the field for anything of interest
    survey_nw:
      train:
        - survey the NW quadrant
        - survey the north-west quadrant
        - survey the northwest quadrant
        - do a survey of the NW quadrant
        - scan the north-west quadrant
        - explore the northwest quadrant
        - sweep the NW quadrant
        - survey the north west area
        - perform a lawnmower survey of the northwest
        - map the NW quadrant
        - run a survey over the north-west sector
        - inspect the whole northwest quadrant
        - cover the NW quadrant with a survey
        - search the north-west quadrant
        - survey the top left quadrant
        - look around the northwest quadrant
      test:
        - "I'd like a complete lawnmower coverage of the sector lying north and west of the map centre"
        - sweep back and forth over the entire upper left portion of the field and report what you see
        - "the north-west quadrant has not been covered yet, run the survey pattern across all of it"
        - "go over every metre of the NW sector, not just its centre"
        - conduct an area survey in the quadrant opposite to the buoy field on the north side
        - explore the north western part of the competition area systematically
        - systematic coverage is needed in the top-left quarter of the map
        - scan the northwest subarea from edge to edge with the sonar on
        - "survey request: quadrant NW, complete coverage"
        - could you inspect the full north-west quarter of the field for anything of interest
    survey_se:
      train:
        - survey the SE quadrant
        - survey the south-east quadrant
        - survey the southeast quadrant
        - do a survey of the SE quadrant
        - scan the south-east quadrant
        - explore the southeast quadrant
        - sweep the SE quadrant
        - survey the south east area
        - perform a lawnmower survey of the southeast
        - map the SE quadrant
        - run a survey over the south-east sector
        - inspect the whole southeast quadrant
        - cover the SE quadrant with a survey
        - search the south-east quadrant
        - survey the bottom right quadrant
        - look around the southeast quadrant
      test:
        - "I'd like a complete lawnmower coverage of the sector lying south and east of the map centre"
        - sweep back and forth over the entire lower right portion of the field and report what you see
        - "the south-east quadrant has not been covered yet, run the survey pattern across all of it"
        - "go over every metre of the SE sector, not just its centre"
        - conduct an area survey in the quadrant below the gate
        - explore the south eastern part of the competition area systematically
        - systematic coverage is needed in the bottom-right quarter of the map
        - scan the southeast subarea from edge to edge with the sonar on
        - "survey request: quadrant SE, complete coverage"
        - could you inspect the full south-east quarter of the field for anything of interest
    survey_sw:
      train:
        - survey the SW quadrant
        - survey the south-west quadrant
        - survey the southwest quadrant
        - do a survey of the SW quadrant
        - scan the south-west quadrant
        - explore the southwest quadrant
        - sweep the SW quadrant
        - survey the south west area
        - perform a lawnmower survey of the southwest
        - map the SW quadrant
        - run a survey over the south-west sector
        - inspect the whole southwest quadrant
        - cover the SW quadrant with a survey
        - search the south-west quadrant
        - survey the bottom left quadrant
        - look around the southwest quadrant
      test:
        - "I'd like a complete lawnmower coverage of the sector lying south and west of the map centre"
        - sweep back and forth over the entire lower left portion of the field and report what you see
        - "the south-west quadrant has not been covered yet, run the survey pattern across all of it"
        - "go over every metre of the SW sector, not just its centre"
        - conduct a plain area survey of the south western quadrant without any buoy reaction
        - explore the south western part of the competition area systematically
        - systematic coverage is needed in the bottom-left quarter of the map
        - scan the southwest subarea from edge to edge with the sonar on
        - "survey request: quadrant SW, complete coverage"
        - could you inspect the full south-west quarter of the field for anything of interest
    survey_center:
      train:
        - survey the center
        - do a central survey
        - survey the centre of the map
        - perform a central survey
        - scan the middle of the area
        - explore the center of the field
        - spiral survey from the center
        - survey the middle of the map
        - run a survey around the center
        - sweep the central area
        - inspect the center of the area
        - do a spiral around the map center
        - survey the central zone
        - search the middle of the field
        - cover the center with a spiral
        - look around the center of the map
      test:
        - start from the very middle of the competition field and spiral outwards looking for objects
        - "the central region between the four quadrants deserves a look, do the spiral pattern there"
        - "I'd like you to explore around the map's midpoint before committing to a quadrant"
        - "coverage of the middle zone is required, begin at the centre and widen the circle"
        - "run the spiral search centred on the field, not on any quadrant"
        - do the survey that starts at the centre of the area and grows outward
        - "central area sweep: spiral from the middle point"
        - have a look at what is in the middle of the field with an expanding spiral
        - "go over the core of the map, the part where all quadrants meet"
        - scan around the midpoint of the whole area in a growing spiral
    cross_gate:
      # Thesis 7.1 lists these for the gate: the same words serve the Zeno mission.
      train:
        - pass through the gate
        - move through the gate
        - pass through
        - cross the gate
        - pass across the gate
        - cross through the gate
        - move across the gate
        - navigate through the gate
        - proceed through the gate
        - advance through the gate
        - go through the gate
        - traverse the gate
        - get through the gate
        - transit the gate
        - pass the gate
        - cross the buoy gate
        - go across the gate
        - pass between the gate buoys
      test:
        - execute gate transit with both reference positions maintained in visual acquisition
        - proceed through the gate aperture maintaining equidistant spacing from the flanking posts
        - gate passage requires navigation through the defined reference channel
        - cross the gate boundary defined by the positioned anchors
        - complete gate traversal by passing through the yellow signal channel
        - transit authorization requires passage through both gate reference positions
        - the gate defines a specific transit corridor that must be followed exactly
        - navigate the gate passage while maintaining proper clearance from the positioned guides
        - gate crossing protocol requires directional passage between both defined positions
        - establish gate clearance by transiting through the complete signal perimeter
    goal_ne:
      train:
        - go to the NE goal
        - go to the north-east goal
        - reach the northeast goal
        - navigate to the NE goal
        - move to the north east goal
        - head to the NE goal
        - go to the center of the NE quadrant
        - reach the north-east subarea center
        - travel to the NE goal point
        - proceed to the northeast goal
        - get to the NE goal
        - go to the goal in the north-east
        - reach the NE waypoint
        - drive to the northeast goal
        - sail to the north-east goal
        - go to the top right goal
      test:
        - bring the vehicle to the middle point of the sector north and east of the centre and hold there
        - I need Zeno parked at the centre of the upper right quarter of the field
        - "navigate toward the north-eastern subarea centre, no survey, just get there"
        - "the north east goal is the next destination, reach it facing north"
        - transit to the fixed point that marks the NE subarea
        - relocate to the goal position of the northeastern quadrant whatever the current heading
        - "destination: goal NE"
        - move the platform until it sits at the north-east goal coordinates
        - go and wait at the point in the centre of the quadrant where the gate lies
        - "set course for the northeast quadrant's goal position and stop there"
    goal_nw:
      train:
        - go to the NW goal
        - go to the north-west goal
        - reach the northwest goal
        - navigate to the NW goal
        - move to the north west goal
        - head to the NW goal
        - go to the center of the NW quadrant
        - reach the north-west subarea center
        - travel to the NW goal point
        - proceed to the northwest goal
        - get to the NW goal
        - go to the goal in the north-west
        - reach the NW waypoint
        - drive to the northwest goal
        - sail to the north-west goal
        - go to the top left goal
      test:
        - bring the vehicle to the middle point of the sector north and west of the centre and hold there
        - I need Zeno parked at the centre of the upper left quarter of the field
        - "navigate toward the north-western subarea centre, no survey, just get there"
        - "the north west goal is the next destination, reach it facing north"
        - transit to the fixed point that marks the NW subarea
        - relocate to the goal position of the northwestern quadrant whatever the current heading
        - "destination: goal NW"
        - move the platform until it sits at the north-west goal coordinates
        - go and wait at the point in the centre of the quadrant left of the gate
        - "set course for the northwest quadrant's goal position and stop there"
    goal_se:
      train:
        - go to the SE goal
        - go to the south-east goal
        - reach the southeast goal
        - navigate to the SE goal
        - move to the south east goal
        - head to the SE goal
        - go to the center of the SE quadrant
        - reach the south-east subarea center
        - travel to the SE goal point
        - proceed to the southeast goal
        - get to the SE goal
        - go to the goal in the south-east
        - reach the SE waypoint
        - drive to the southeast goal
        - sail to the south-east goal
        - go to the bottom right goal
      test:
        - bring the vehicle to the middle point of the sector south and east of the centre and hold there
        - I need Zeno parked at the centre of the lower right quarter of the field
        - "navigate toward the south-eastern subarea centre, no survey, just get there"
        - "the south east goal is the next destination, reach it facing north"
        - transit to the fixed point that marks the SE subarea
        - relocate to the goal position of the southeastern quadrant whatever the current heading
        - "destination: goal SE"
        - move the platform until it sits at the south-east goal coordinates
        - go and wait at the point in the centre of the quadrant below the gate
        - "set course for the southeast quadrant's goal position and stop there"
    goal_sw:
      train:
        - go to the SW goal
        - go to the south-west goal
        - reach the southwest goal
        - navigate to the SW goal
        - move to the south west goal
        - head to the SW goal
        - go to the center of the SW quadrant
        - reach the south-west subarea center
        - travel to the SW goal point
        - proceed to the southwest goal
        - get to the SW goal
        - go to the goal in the south-west
        - reach the SW waypoint
        - drive to the southwest goal
        - sail to the south-west goal
        - go to the bottom left goal
      test:
        - bring the vehicle to the middle point of the sector south and west of the centre and hold there
        - I need Zeno parked at the centre of the lower left quarter of the field
        - "navigate toward the south-western subarea centre, no survey, just get there"
        - "the south west goal is the next destination, reach it facing north"
        - transit to the fixed point that marks the SW subarea
        - relocate to the goal position of the southwestern quadrant whatever the current heading
        - "destination: goal SW"
        - move the platform until it sits at the south-west goal coordinates
        - go and wait at the centre of the quadrant where the buoy field lies without mapping it
        - "set course for the southwest quadrant's goal position and stop there"
    goal_received: &goal_received
      train:
        - reach the waypoint
        - go to the waypoint
        - go to the received goal
        - reach the received waypoint
        - go to the received coordinates
        - move to the waypoint
        - navigate to the waypoint
        - head to the waypoint
        - reach the waypoint from the UAV
        - go to the waypoint sent by the UAV
        - reach the goal we received
        - go to the given coordinates
        - travel to the received goal
        - reach the target position
        - proceed to the waypoint
        - get to the waypoint
        - reach the destination
        - navigate to the goal
      test:
        - acquire the externally transmitted coordinates and then bring the vehicle to that exact spot
        - "the destination has been broadcast by the surface team, proceed there without delay"
        - I would like the vehicle positioned at the goal that the receiver is expected to provide
        - "the drone has shared the location of a waypoint, reach it in autonomous navigation"
        - navigate toward the communicated target location and hold position once there
        - "relocate the platform to the waypoint, whatever the current heading happens to be"
        - the mission requires arrival at the destination before anything else is attempted
        - compute a path to the goal point and follow it until it is reached
        - "reach the position defined by the target coordinates, ignoring any floating debris"
        - steer to the waypoint that marks the start of the competition course
    map_buoys: &map_buoys
      train:
        - map the buoy area
        - map the area with buoys
        - create a map of the buoy area
        - map the buoy field
        - chart the buoy area
        - map out the buoy area
        - map the buoys zone
        - build a map of the buoy area
        - map the region with the buoys
        - make a map of the buoy zone
        - generate a map of the buoy area
        - map the area of the buoys
        - find all the buoys
        - locate every buoy in the area
        - map the coloured buoys
        - produce a geo-localized map of the buoys
        - map the buoy area with plan A
        - find the positions of the buoys
      test:
        - "the buoy area needs to be charted in detail, with the position of every coloured buoy"
        - put together a map of the zone where the buoys are expected to be
        - "mapping time: the buoy area, every buoy located"
        - provide a geo-localized map with the buoy positions of the coloured buoy area
        - "could you build the chart of that buoy region for me, with all detected buoys"
        - go over the buoy zone and record where each buoy of colour lies
        - cartography of the buoy area is required before the next phase
        - "the area with the buoys must be mapped, locate each of them"
        - establish a verified map of the buoys scattered in the competition area
        - map the coloured buoy area so that the judges get every buoy position
    map_buoys_b:
      train:
        - map the buoy area with plan B
        - map the buoys with the backup plan
        - use plan B to map the buoy area
        - map the buoy area B
        - map the buoy area in the south-west
        - map the buoys in the southwest area
        - map the other buoy area
        - run the second plan for the buoy map
        - map the buoy field with the alternative area
        - chart the buoys with plan B
        - use the backup area to find all the buoys
        - try the plan B buoy map
        - map the buoy area with the second plan
        - switch to plan B and map the buoys
        - map the southwest buoy field
        - run map buoy area B
      test:
        - "plan A did not pay off last time, so chart the coloured buoys using the alternative survey area"
        - "the buoys are probably in the other zone, build their map with the backup configuration"
        - "go for the secondary buoy mapping mission, the one over the south western field"
        - "I want the buoy positions mapped, but with the fallback plan rather than the first one"
        - "buoy map: plan B area"
        - produce the geo-localized buoy map from the survey of the southwest field
        - use the contingency mission to locate every buoy of colour
        - the mapping should be done on the alternative buoy area this time
        - "repeat the buoy mapping elsewhere: the backup zone in the south west"
        - chart the buoy field with the second of the two prepared plans
    buoy_moves: &buoy_moves
      train:
        - perform the moves for each buoy
        - do the buoy moves
        - make the moves around the buoys
        - turn around each buoy
        - react to each buoy
        - make move A
        - perform the move for every buoy colour
        - circle each buoy
        - do the manoeuvre for each buoy
        - move around the buoys
        - execute the moves based on the buoys
        - detect the colour of each buoy and react
        - perform the buoy reactions
        - "do the moves for the red, white and black buoys"
        - make the move for each coloured buoy
        - turn around the coloured buoys
        - perform the buoy moves with plan A
        - react to the buoys in the specified mode
      test:
        - detect the colors of each buoy and react in a specific mode
        - determine the colours of each buoy within the area and execute actions in the designated response mode
        - "every coloured buoy calls for its own reaction, carry them all out"
        - go around each of the buoys as the rules prescribe for its colour
        - "perform the turning manoeuvre next to every buoy, one colour after the other"
        - "the buoys must each be circled, start with whichever is known"
        - carry out the colour-specific behaviour at each buoy of the field
        - "buoy reactions: all colours, standard plan"
        - make the vehicle turn around every buoy it has to react to
        - "execute the reaction to the black, red and white buoys"
    buoy_moves_b:
      train:
        - perform the moves for each buoy with plan B
        - do the buoy moves with the backup plan
        - make move B
        - make the moves around the buoys in the south-west
        - use plan B for the buoy moves
        - react to each buoy with plan B
        - turn around each buoy in the southwest area
        - perform the buoy moves in the other area
        - circle each buoy using the backup area
        - do the moves for every buoy with the second plan
        - switch to plan B and move around the buoys
        - run the plan B buoy reactions
        - perform the buoy reactions in the southwest
        - make the moves with the alternative area
        - react to the buoys with the second plan
        - do make move B
      test:
        - "the first search for the buoys came up empty, carry out the colour reactions using the fallback area"
        - "go around each buoy, but look for them in the south western field this time"
        - I want the buoy manoeuvres done with the backup configuration rather than the first one
        - "buoy reactions: all colours, plan B"
        - use the contingency mission to circle every buoy of colour
        - perform the turning manoeuvres next to the buoys of the alternative area
        - "the buoys are probably in the other zone, react to each of them there"
        - carry out the colour-specific behaviour at each buoy using the second of the two plans
        - "execute the reactions to the black, red and white buoys with plan B"
        - "make the vehicle turn around every buoy, searching the southwest field if needed"
    out_of_domain: &out_of_domain
      train:
        - inspect the pipeline structure
        - survey the pipeline structure
        - find the pipeline
        - locate the pipeline
        - detect the damage on the pipe
        - find the red marker on the pipes
        - measure the damage
        - close the valve
        - grab the ring
        - bring the ring to the surface
        - follow the pipe
        - inspect the pipe for markers
        - take a photo of the boat
        - dive to ten meters
        - surface now
        - identify the manipulation console
        - check the battery level
        - dock the vehicle
      test:
        - could you parse that pipeline thing
        - survey the pipeline structure and determine the dimensions of the damage
        - "detect, localize and determine the dimensions of the red marker on the damaged pipe"
        - follow and inspect the pipe while identifying the coloured markers along it
        - recognise the black number over the red marker of the manipulation console
        - stay in touch with the damaged pipe and close the valve
        - grab the ring-pole and bring it up to the surface
        - look for the pipeline and tell me its length
        - "take a picture of the judges' boat before the next mission"
        - go down to the seabed and collect a sample
    stop:
      train:
        - stop the mission
        - stop
        - abort the mission
        - halt
        - stop everything
        - stop the vehicle
        - cancel the mission
        - stop now
        - abort
        - stop the current mission
        - halt the vehicle
        - emergency stop
        - stop the guidance
        - terminate the mission
        - stop moving
        - kill the mission
        - hold on and stop
        - cease the mission
      test:
        - "something is wrong, bring everything to a halt immediately"
        - I want the vehicle to stop whatever it is doing right now
        - cancel the ongoing operation and keep the vehicle still
        - "the session is over, stop the vehicle and wait there"
        - "abort: stop the running mission"
        - "put an end to the current task, do not start anything else"
        - "freeze the guidance, we are done for now"
        - interrupt the mission in progress at once
        - call off the current mission and stay put
        - "stop all operations, the judges asked us to end the run"
    # The same commands, asked again after their mission already succeeded: the repeat prompt (6.5). Separate
    # groups, since a repeat answered "yes" and one answered "no" differ by the answer, not by the memory.
    map_buoys_again: *map_buoys
    map_buoys_again_no: *map_buoys
    buoy_moves_again: *buoy_moves
    buoy_moves_again_no: *buoy_moves
    goal_received_again: *goal_received
    out_of_domain_again: *out_of_domain

  plans:
    - id: survey_ne
      request: survey_ne
      plan: [NE quadrant survey]
      memory: &session_states
        - {buoys_found: [], completed_missions: []}
        - {buoys_found: [], completed_missions: [go to received goal]}
        - {buoys_found: [yellow], completed_missions: [go to received goal, cross gate]}
        - {buoys_found: [yellow, red, white, black], completed_missions: [go to received goal, cross gate, map buoy area B]}
        - {buoys_found: [yellow, red, white, black],
           completed_missions: [go to received goal, cross gate, map buoy area B, make move black A, make move red A, make move white A]}
        - {buoys_found: [red, white, black], completed_missions: [make move black B, make move red B, make move white B]}
        - {buoys_found: [yellow], completed_missions: [central survey, go to received goal, cross gate]}
      corrections:
        - previous: [go to NE goal]
          clarifications: ["no, survey the whole quadrant", "not the goal, I want the full NE quadrant surveyed"]
        - previous: [NW quadrant survey]
          clarifications: ["no, the north-east one", "wrong quadrant: east, not west"]
    - id: survey_nw
      request: survey_nw
      plan: [NW quadrant survey]
      memory: *session_states
      corrections:
        - previous: [go to NW goal]
          clarifications: ["no, survey the whole quadrant", "not the goal, I want the full NW quadrant surveyed"]
        - previous: [NE quadrant survey]
          clarifications: ["no, the north-west one", "wrong quadrant: west, not east"]
    - id: survey_se
      request: survey_se
      plan: [SE quadrant survey]
      memory: *session_states
      corrections:
        - previous: [go to SE goal]
          clarifications: ["no, survey the whole quadrant", "not the goal, I want the full SE quadrant surveyed"]
        - previous: [map buoy area A]
          clarifications: ["no, just a plain survey of the south-east quadrant", "not the buoy map, a quadrant survey"]
    - id: survey_sw
      request: survey_sw
      plan: [SW quadrant survey]
      memory: *session_states
      corrections:
        - previous: [go to SW goal]
          clarifications: ["no, survey the whole quadrant", "not the goal, I want the full SW quadrant surveyed"]
        - previous: [map buoy area B]
          clarifications: ["no, just a plain survey of the south-west quadrant", "not the buoy map, a quadrant survey"]
    - id: survey_center
      request: survey_center
      plan: [central survey]
      memory: *session_states
    - id: cross_gate
      request: cross_gate
      plan: [cross gate]
      memory: *session_states
    - id: goal_ne
      request: goal_ne
      plan: [go to NE goal]
      memory: *session_states
      corrections:
        - previous: [NE quadrant survey]
          clarifications: ["no survey, just go to the goal", "only reach the NE goal point"]
    - id: goal_nw
      request: goal_nw
      plan: [go to NW goal]
      memory: *session_states
      corrections:
        - previous: [NW quadrant survey]
          clarifications: ["no survey, just go to the goal", "only reach the NW goal point"]
    - id: goal_se
      request: goal_se
      plan: [go to SE goal]
      memory: *session_states
      corrections:
        - previous: [SE quadrant survey]
          clarifications: ["no survey, just go to the goal", "only reach the SE goal point"]
    - id: goal_sw
      request: goal_sw
      plan: [go to SW goal]
      memory: *session_states
      corrections:
        - previous: [SW quadrant survey]
          clarifications: ["no survey, just go to the goal", "only reach the SW goal point"]
    - id: goal_received
      request: goal_received
      plan: [go to received goal]
      memory: *session_states
      corrections:
        - previous: [go to NE goal]
          clarifications: ["no, the goal we received", "not a quadrant goal: the waypoint from the UAV"]
    - id: map_buoys
      request: map_buoys
      plan: [map buoy area A]
      memory: *session_states
      corrections:
        - previous: [make move A]
          clarifications: ["no moves yet, only map the buoys", "I asked for the map of the buoy area, not the reactions"]
        - previous: [map buoy area B]
          clarifications: [start with plan A, "use the first plan, A"]
    - id: map_buoys_repeat_yes
      request: map_buoys_again
      plan: [map buoy area A]
      prompt_type: repeat
      memory: &after_map_a
        - {buoys_found: [yellow, red, white, black], completed_missions: [go to received goal, cross gate, make move black B, make move red B, make move white B, map buoy area A]}
        - {buoys_found: [red, white, black], completed_missions: [make move black B, make move red B, make move white B, map buoy area A]}
      repeat_previous: [map buoy area A]
      repeat: [do it again, run it once more, once more please, again with the new parameters, I changed the area, run it again]
    - id: map_buoys_b
      request: map_buoys_b
      plan: [map buoy area B]
      memory: *session_states
      corrections:
        - previous: [map buoy area A]
          clarifications: ["no, plan B", "the other area: B"]
        - previous: [make move B]
          clarifications: ["only the map, no moves", "I want the buoy map with plan B, not the moves"]
    # Failure contexts recorded from the trees (python -m zeno_ros.experiment.failures); test_slm_failures.py
    # checks they still match what the simulator produces.
    - id: map_buoys_after_a_failed
      request: map_buoys
      plan: [map buoy area B]
      prompt_type: failure
      memory:
        - {buoys_found: [yellow], completed_missions: [go to received goal, cross gate]}
        - {buoys_found: [], completed_missions: []}
        - {buoys_found: [], completed_missions: [go to received goal]}
      failure:
        task: map buoy area A
        previous_response: [map buoy area A]
        events: &map_a_failed
          - Task 'map buoy area A' started.
          - Mission 1 started.
          - Mission reset initiated.
          - Map area mission started.
          - Survey operations are underway.
          - System is configuring parameters.
          - Initiating survey operations.
          - Guidance is ready.
          - System and guidance are ready.
          - Survey operations are underway.
          - Survey was completed successfully.
          - Mission FAILED - 0 of 3 buoys found
          - The mission failed.
          - Step 'area mapped' failed.
          - Task 'map buoy area A' failed.
        remaining: []
    - id: map_buoys_repeat_no
      request: map_buoys_again_no
      plan: [map buoy area B]
      prompt_type: repeat
      memory: *after_map_a
      repeat_previous: [map buoy area A]
      repeat: ["no", "no, use plan B", "no, try the other area", "no, the backup plan", "not again, switch to B", "no thanks"]
    - id: buoy_moves
      request: buoy_moves
      plan: [make move A]
      memory: *session_states
      corrections:
        - previous: [map buoy area A]
          clarifications: ["the map is done, now the moves around the buoys", "no, I want the reactions to each buoy"]
        - previous: [make move B]
          clarifications: [start with plan A, "use the first plan, A"]
    - id: buoy_moves_repeat_yes
      request: buoy_moves_again
      plan: [make move A]
      prompt_type: repeat
      memory: &after_moves_a
        - {buoys_found: [yellow, red, white, black],
           completed_missions: [go to received goal, cross gate, map buoy area B, make move black A, make move red A, make move white A]}
        - {buoys_found: [red, white, black], completed_missions: [map buoy area B, make move black A, make move red A, make move white A]}
      repeat_previous: [make move A]
      repeat: [do it again, run it once more, once more please, again with the new parameters, I changed the moves, run it again]
    - id: buoy_moves_b
      request: buoy_moves_b
      plan: [make move B]
      memory: *session_states
      corrections:
        - previous: [make move A]
          clarifications: ["no, plan B", "the other area: B"]
        - previous: [map buoy area B]
          clarifications: ["not only the map, do the moves", "I want the moves with plan B"]
    - id: buoy_moves_after_a_failed_gate
      request: buoy_moves
      plan: [make move B]
      prompt_type: failure
      memory:
        - {buoys_found: [yellow], completed_missions: [go to received goal, cross gate]}
      failure:
        task: make move black A
        previous_response: [make move A]
        events:
          - Task 'make move black A' started.
          - Mission 1 started.
          - Mission reset initiated.
          - Move mission started.
          - Checking mission memory for buoy information.
          - Loaded 2 buoys from mission memory.
          - Buoy not in memory - executing FindBuoy mission...
          - Survey operations are underway.
          - System is configuring parameters.
          - Initiating survey operations.
          - Guidance is ready.
          - System and guidance are ready.
          - Survey operations are underway.
          - Survey was completed successfully.
          - Mission FAILED - target buoy NOT found
          - The mission failed.
          - Step 'buoy found' failed.
          - Task 'make move black A' failed.
        remaining: [make move red A, make move white A]
    - id: buoy_moves_after_a_failed
      request: buoy_moves
      plan: [make move B]
      prompt_type: failure
      memory:
        - {buoys_found: [], completed_missions: []}
        - {buoys_found: [], completed_missions: [go to received goal]}
      failure:
        task: make move black A
        previous_response: [make move A]
        events:
          - Task 'make move black A' started.
          - Mission 1 started.
          - Mission reset initiated.
          - Move mission started.
          - Checking mission memory for buoy information.
          - Loaded 0 buoys from mission memory.
          - Buoy not in memory - executing FindBuoy mission...
          - Survey operations are underway.
          - System is configuring parameters.
          - Initiating survey operations.
          - Guidance is ready.
          - System and guidance are ready.
          - Survey operations are underway.
          - Survey was completed successfully.
          - Mission FAILED - target buoy NOT found
          - The mission failed.
          - Step 'buoy found' failed.
          - Task 'make move black A' failed.
        remaining: [make move red A, make move white A]
    - id: buoy_moves_repeat_no
      request: buoy_moves_again_no
      plan: [make move B]
      prompt_type: repeat
      memory: *after_moves_a
      repeat_previous: [make move A]
      repeat: ["no", use plan B, "no, try the other area", "no, the backup plan", "not again, switch to B", "no thanks"]
    - id: skip
      request: out_of_domain
      plan: [skip]
      memory: *session_states
      corrections:
        - previous: [NE quadrant survey]
          clarifications: [there is no pipeline mission, "no, this cannot be done: skip it"]
    # Missions without a plan B: "no" to repeating them does nothing.
    - id: skip_goal_again
      request: goal_received_again
      plan: [skip]
      prompt_type: repeat
      memory:
        - {buoys_found: [], completed_missions: [go to received goal]}
        - {buoys_found: [yellow], completed_missions: [go to received goal, cross gate]}
      repeat_previous: [go to received goal]
      repeat: ["no", skip this, "no, skip it", "no, leave it", "not needed, skip"]
    - id: skip_moves_b_again
      request: buoy_moves_again_no
      plan: [skip]
      prompt_type: repeat
      memory:
        - {buoys_found: [red, white, black], completed_missions: [make move black B, make move red B, make move white B]}
      repeat_previous: [make move B]
      repeat: ["no", skip this, "no, skip it", "no, leave it", "not needed, skip"]
    - id: stop_mission
      request: stop
      plan: [stop_mission]
      memory: *session_states

# Words the lexical paraphraser may swap for the confidence variants. Directions, plan letters and colours
# are never swapped: they decide the mission.
confidence:
  synonyms:
    survey: [scan, sweep, explore]
    go to: [reach, head to, navigate to]
    map: [chart]
    perform: [do, carry out, execute]
    stop: [halt, abort]
    cross: [go through, traverse, pass through]
  fillers: [please, now, could you, right away]

