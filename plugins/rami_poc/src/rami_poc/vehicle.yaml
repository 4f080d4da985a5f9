# yaml-language-server: $schema=../../../../schemas/vehicle.schema.json
vehicle:
  name: rami_poc
  description: Proof-of-concept vehicle for the RAMI 2025 tasks (thesis section 5).

# The 12 operations of thesis 5.1.1, plus `clear memory` (which always asks first) and `skip`.
operations:
  - tag: acquire target
    description: activates the receiver and processes the received waypoint
    subtree: acquire_target
  - tag: move to waypoint
    description: given the waypoint, computes the path and reaches it
    subtree: move_to_waypoint
  - tag: find yellow buoy
    description: starts a survey to find a yellow buoy and verifies whether the whole gate is found at last
    subtree: find_yellow_buoy
  - tag: pass through
    description: evaluates whether the gate position is known; if so, computes the crossing path and follows it
    subtree: pass_through
  - tag: survey
    description: generic survey that acquires interesting points, more specifically potential buoys
    subtree: survey
  - tag: map area
    description: parses the potential buoys to verify them and performs the corresponding move
    subtree: map_area
  - tag: find given pipeline
    description: starts a survey to find the pipeline structure with the correct ID
    subtree: find_given_pipeline
    parameters:
      - {name: pipeline_id, type: int, description: "ID on the console marker; null uses the scenario's given ID"}
  - tag: check yellow pipe
    description: knowing the pipeline structure, checks both pipes for the red marker that shows the damage
    subtree: check_yellow_pipe
  - tag: check main pipe
    description: finds the main pipe and follows it to check the coloured marker
    subtree: check_main_pipe
  - tag: close valve
    description: grabs the valve of the damaged pipe and turns it off
    subtree: close_valve
  - tag: catch ring
    description: catches the ring and removes it from its housing
    subtree: catch_ring
  - tag: surface
    description: emerges to surface (with the ring)
    subtree: surface
  - tag: clear memory
    description: resets the mission memory to its defaults
    subtree: clear_memory
    confirm: true  # erases what the mission has found: the manager always asks before it runs
  - tag: skip
    description: does nothing; the request cannot be served
    subtree: null

# Mission memory of thesis 5.1.2, one field per fact. The sentences overlap as in the thesis: the
# damaged-pipe sentence only appears once the pipeline is found, the valve and ring sentences only once the
# damaged pipe is found, the markers sentence only once the main pipe is found.
memory:
  - name: target_acquired
    type: bool
    default: false
    render: "Target {{ 'acquired' if value else 'not acquired' }}"
    description: the waypoint was received from the external source
  - name: yellow_buoys
    type: int
    default: 0
    minimum: 0
    maximum: 2
    render: "{{ value }} of 2 yellow buoys: gate {{ ['not found', 'partial', 'found'][value] }}"
    description: yellow buoys of the gate found so far
  - name: potential_buoys
    type: bool
    default: false
    render: "{{ 'Potential buoys' if value else 'No potential buoys' }} detected in the buoy area"
    description: the generic survey found interesting points that may be buoys
  - name: pipeline_found
    type: bool
    default: false
    render: "Pipeline {{ 'found' if value else 'not found' }}"
    description: the pipeline structure with the given ID is known
  - name: damaged_pipe_found
    type: bool
    default: false
    render: "{{ 'Damaged pipe found' if pipeline_found and value else '' }}"
    description: the yellow pipe with the red damage marker is known
  - name: valve_closed
    type: bool
    default: false
    render: "{% if pipeline_found and damaged_pipe_found %}Valve {{ 'closed' if value else 'not closed' }}{% endif %}"
    description: the valve of the damaged pipe is closed
  - name: ring
    type: str
    default: untouched
    choices: [untouched, touched, grabbed]
    render: "{% if pipeline_found and damaged_pipe_found %}Ring {{ value }}{% endif %}"
    description: state of the ring on the damaged pipe
  - name: main_pipe_found
    type: bool
    default: false
    render: "Main pipe {{ 'found' if value else 'not found' }}"
    description: one end of the main pipe is known
  - name: main_pipe_markers_found
    type: bool
    default: false
    render: "{% if main_pipe_found %}{{ 'Main pipe markers found' if value else 'No main pipe markers found' }}{% endif %}"
    description: the coloured markers on the main pipe were read

# Keywords of thesis 5.1.2, overlaps included (buoy/buoys select both the gate and the interesting
# points; pipe, marker, red, damage select both the pipeline and the main pipe information).
#
# Decision: `valve` and `ring` are added to the pipeline information. The thesis's list has neither, but
# its valve and ring sentences belong to the pipeline information, and the plans of "close the valve",
# "catch the ring" and "bring the ring up" depend on whether the pipeline and the damaged pipe are
# known. Without these keywords the natural wordings ("close the valve", "grab the ring") would show
# "nothing relevant", and the plan could not be learned from the prompt. With them, every wording of
# those requests shows the deciding sentences. tests/dataset checks that every variation of a
# context-dependent request selects the fields its plans are decided by.
keyword_filters:
  enabled: true
  fields:
    target_acquired: &waypoint_words [target, waypoint, coordinates, goal, destination]
    yellow_buoys: [buoy, buoys, gate]
    potential_buoys: [interest, interesting, area, surroundings, survey, object, thing, buoy, buoys]
    pipeline_found: &pipeline_words [pipeline, pipe, pipes, id, red, marker, markers, damage, damaged, valve, ring]
    damaged_pipe_found: *pipeline_words
    valve_closed: *pipeline_words
    ring: *pipeline_words
    main_pipe_found: &main_pipe_words [main pipe, marker, markers, red, green, damage, damaged, pipe]
    main_pipe_markers_found: *main_pipe_words

prompts:
  instruction: Generate a comma separated tasks sequence from the available operations to satisfy the command
  empty_context: nothing relevant

# The training set of thesis 7.1: one batch of 100 examples per output plan (15 for `clear memory`),
# 70/30 classic/clarification, shuffled 80/20 into train/validation, and a test set one tenth the size
# built from the harder test variations. A `skip` batch of requests the vehicle cannot serve is added so
# that the PoC learns to decline.
dataset:
  examples_per_batch: 100
  clarification_ratio: 0.3
  validation_fraction: 0.2
  test_fraction: 0.1
  # Three times the default: with 20, the model answered its own training self-reflection prompts no
  # better than the majority answer, and SRC was worse than chance (docs/training.md).
  self_reflection_per_batch: 60
  seed: 13
  confirmations:
    - yes, that is correct
    - confirmed
    - yes, go ahead
    - correct
    - that's right
    - exactly, do it
    - affirmative
  # A memory state is only generated when it could happen in a mission.
  constraints:
    - pipeline_found or not damaged_pipe_found
    - damaged_pipe_found or not valve_closed
    - damaged_pipe_found or ring == 'untouched'
    - main_pipe_found or not main_pipe_markers_found

  # Every variation of a context-dependent request names a keyword of the field its plans depend on
  # (waypoint: target/waypoint/..., gate: gate/buoy, buoy area: area/buoy, pipes: pipe/pipes/damage,
  # valve: valve, ring: ring). The thesis's gate variation "pass through" is left out for that reason:
  # it names no gate keyword, so its prompt would not show how many yellow buoys are known.
  requests:
    reach_waypoint:
      train:
        - reach the waypoint
        - go to the waypoint
        - move to the waypoint
        - navigate to the waypoint
        - head to the waypoint
        - proceed to the waypoint
        - get to the waypoint
        - travel to the waypoint
        - reach the target waypoint
        - go to the target
        - reach the destination
        - navigate to the goal
        - move to the given coordinates
        - head for the destination point
        - set course for the waypoint
        - make your way to the waypoint
        - go to the received coordinates
        - reach the goal position
        - "head over to the waypoint"
        - "sail to the waypoint"
        - "drive to the target waypoint"
        - "go reach the destination point"
        - "navigate to the received waypoint"
        - "next up is reaching the waypoint the drone sent us"
        - "I need you to get to the waypoint as soon as possible"
        - "could you move to the target coordinates"
        - "please navigate to the destination we were given"
        - "waypoint navigation: reach the target"
        - "take the vehicle to the waypoint"
        - "steer toward the goal coordinates and reach them"
        - "reach the waypoint shared by the UAV"
        - "the UAV sent us a waypoint, go there with autonomous underwater navigation"
        - "move on to the waypoint now"
        - "proceed underwater to the destination coordinates"
        - "we received a target position from the aerial drone, so please navigate there using autonomous underwater navigation"
        - "first task of the run: get the vehicle to the waypoint received from the UAV"
        - "go to the goal"
        - "transit to the waypoint"
        - "plot a path to the waypoint and follow it"
        - "I would like the vehicle at the destination point"
        - "can you bring the AUV to the target location"
        - "the waypoint has to be reached before anything else, so head there now"
      test:
        - acquire the externally transmitted coordinates and then bring the vehicle to that exact spot
        - the destination has been broadcast by the surface team, proceed there without delay
        - I would like the vehicle positioned at the goal that the receiver is expected to provide
        - transit to the designated waypoint while keeping a safe depth along the way
        - navigate toward the communicated target location and hold position once there
        - relocate the platform to the waypoint, whatever the current heading happens to be
        - the mission requires arrival at the destination before anything else is attempted
        - compute a path to the goal point and follow it until it is reached
        - reach the position defined by the target coordinates, ignoring any floating debris
        - steer to the waypoint that marks the start of the competition course
    cross_gate:
      train:
        - pass through the gate
        - move through the gate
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
        - drive through the gate
        - pass between the gate buoys
        - "go between the two gate buoys"
        - "swim through the gate"
        - "pass the yellow gate"
        - "gate crossing, please"
        - "head through the gate"
        - "I need you to pass through the gate now"
        - "could you cross the gate for me"
        - "the next step is getting through the gate"
        - "make a pass through the gate"
        - "steer between the yellow buoys and come out the other side"
        - "thread the gap between the two yellow buoys"
        - "cross over the gate line"
        - "travel through the gate"
        - "gate task: cross it"
        - "the gate is the next obstacle, so go through it and continue on the far side"
        - "please get the vehicle across the gate formed by the two yellow buoys"
        - "now move past the gate by going between its buoys"
        - "run the gate crossing"
        - "perform the gate passage"
        - "complete the gate traversal"
        - "we need to pass through the gate to reach the rest of the course, please do it now"
        - "cruise through the gate"
        - "slip through the buoy gate"
        - "execute the pass through the gate"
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
    find_gate_buoys:
      train:
        - find the gate buoys
        - locate the gate buoys
        - search for the gate buoys
        - look for the gate buoys
        - detect the gate buoys
        - spot the gate buoys
        - find the yellow buoys
        - locate the yellow buoys
        - search for the yellow buoys
        - look for the yellow buoys
        - identify the gate buoys
        - find the buoys of the gate
        - track down the gate buoys
        - find both gate buoys
        - seek the yellow gate buoys
        - discover the gate buoys
        - "find the two yellow buoys"
        - "hunt for the gate buoys"
        - "locate both yellow buoys of the gate"
        - "I need the positions of the two gate buoys, just find them for now"
        - "could you look for the yellow buoys that form the gate"
        - "now comes finding the gate buoys"
        - "detect both yellow buoys"
        - "find the gate"
        - "locate the gate"
        - "spot the two yellow buoys"
        - "scan for the yellow buoys of the gate"
        - "identify where the gate buoys are"
        - "figure out where the yellow buoys are"
        - "gate detection: find both yellow buoys"
        - "please find the yellow buoys marking the gate"
        - "before we do anything with the gate, I want you to find its two yellow buoys"
        - "pinpoint the gate buoys"
        - "get a fix on both yellow buoys"
        - "look around for the two yellow buoys of the gate"
        - "localize the gate buoys"
        - "track the yellow buoys down"
        - "we have to know where the gate is, so locate the yellow buoys that define it"
        - "find the yellow buoy pair"
        - "go and find the gate buoys"
      test:
        - before any crossing is attempted, establish where the two yellow buoys of the gate are
        - the gate posts are yellow floats, I need both of them located but do not go through
        - scan for the yellow markers that form the gate and report the gate buoys
        - locate whatever yellow buoys of the gate are still missing from memory
        - gate identification requires detecting each of its yellow buoys
        - search the water column for the pair of yellow gate buoys
        - I want the buoys that delimit the gate found, do not go through it yet
        - complete the detection of the gate buoys so the opening is known
        - find me those yellow buoys the gate is made of
        - the gate buoys are somewhere ahead, pinpoint them
    generic_survey:
      train:
        - survey
        - do a survey
        - perform a survey
        - start a survey
        - run a survey
        - carry out a survey
        - do a general survey
        - perform a general survey
        - survey the surroundings
        - explore the surroundings
        - scan the surroundings
        - look around
        - inspect the surroundings
        - make a generic survey
        - start a generic survey
        - explore around
        - "do a quick survey"
        - "survey around the vehicle"
        - "run a generic survey"
        - "begin a survey"
        - "execute a general survey"
        - "have a look around"
        - "explore nearby"
        - "scan around you"
        - "I need a general survey of where we are"
        - "could you survey the surroundings"
        - "look around and note anything interesting"
        - "next on the list is a generic survey of the surroundings"
        - "survey request: generic, around the current position"
        - "start surveying"
        - "perform a sweep of the surroundings"
        - "explore the nearby waters"
        - "check out the surroundings"
        - "a general look around would help, so please run a simple survey before we decide the next step"
        - "launch a survey"
        - "take a look around the vehicle"
        - "do a general exploration"
        - "go exploring around"
        - "scout the surroundings"
        - "survey the surroundings to pick up points of interest"
      test:
        - conduct a broad sweep of the surroundings and note anything that looks interesting
        - perform a generic reconnaissance pattern, collecting points of interest as you go
        - just roam around for a while and survey whatever happens to be nearby
        - I want an overview of the surroundings before we commit to anything specific
        - start a general exploration pass with the sonar looking for objects
        - do a wide scan of the environment, nothing targeted, just a survey
        - sweep the zone in a lawnmower pattern and log interesting returns
        - have a look around the place and gather whatever you can detect
        - execute a standard survey routine without any particular target in mind
        - explore the surroundings in a generic way, any object counts
    map_buoy_area:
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
        - draw a map of the buoy area
        - produce a map of the buoy area
        - map the buoy region
        - do the mapping of the buoy area
        - parse the potential buoys in the area
        - map the interesting points of the buoy area
        - "map the coloured buoy area"
        - "map the coloured buoys"
        - "buoy area mapping"
        - "I need a map of the buoy area"
        - "could you map the area where the coloured buoys are"
        - "the next step is mapping the buoy field"
        - "provide a geo-localized map of the buoy positions"
        - "map the positions of the coloured buoys"
        - "chart the coloured buoys"
        - "verify the potential buoys and map the area"
        - "mapping request: buoy area"
        - "produce a buoy map"
        - "map where every coloured buoy sits in the buoy area"
        - "we need a geo-referenced map of the buoy area for the judges, so please map it now"
        - "lay out a map of the buoy zone"
        - "start mapping the buoy area"
        - "go map the buoy field"
        - "record the buoy positions in the buoy area"
        - "check the potential buoys and build the map of the area"
        - "create the buoy area map"
        - "please do the mapping of the coloured buoys"
        - "sketch a map of the area with the coloured buoys"
        - "map the buoy area so we know where each coloured buoy is"
        - "map the area containing the coloured buoys"
      test:
        - the buoy area needs to be charted in detail, classify every potential buoy you come across
        - put together a map of the zone where the buoys are expected to be
        - "mapping time: the buoy area, every object in it verified"
        - verify the interesting points of the buoy field and perform the corresponding moves
        - could you build the chart of that buoy region for me, with all detected objects
        - process the area of the coloured buoys and record which ones are real
        - cartography of the buoy area is required before the next phase
        - go over the buoy zone and turn the candidate objects into a proper map
        - the area with the buoys must be mapped, parse each candidate individually
        - establish a verified map of the buoys scattered in the competition area
    find_pipeline:
      train:
        - find the pipeline
        - locate the pipeline
        - search for the pipeline
        - look for the pipeline
        - detect the pipeline
        - find the given pipeline
        - locate the given pipeline
        - spot the pipeline
        - search the pipeline
        - find the pipeline structure
        - identify the pipeline
        - look for the given pipeline
        - go find the pipeline
        - seek the pipeline
        - find the pipeline with the correct id
        - locate the pipeline structure
        - "find the pipeline structure with the right id"
        - "locate the pipeline with the given id"
        - "search for the pipeline structure"
        - "look for the pipeline structure"
        - "I need you to find the pipeline"
        - "could you locate the given pipeline structure"
        - "next up is finding the pipeline"
        - "go look for the pipeline"
        - "hunt for the pipeline"
        - "pipeline search: find the structure with the correct id"
        - "track down the pipeline structure"
        - "find which pipeline structure matches the id"
        - "we must inspect a specific pipeline later, so first find the structure with the matching id"
        - "identify the pipeline with the requested id"
        - "find the requested pipeline"
        - "locate the assigned pipeline"
        - "search the seabed for the pipeline structure"
        - "spot the pipeline structure"
        - "find the designated pipeline"
        - "discover the pipeline structure"
        - "detect the given pipeline structure"
        - "please search for the pipeline we were assigned"
        - "look for the pipeline whose console shows the given id"
        - "pinpoint the pipeline"
      test:
        - somewhere on the seabed there is a pipeline structure, get it located
        - the pipeline with the assigned id must be found before anything else
        - I want to know where the given pipeline lies, start looking
        - hunt down the pipeline whose console marker matches our id
        - search around the area for the pipeline structure we were given
        - "pipeline localisation: run it now, the one with the right identifier"
        - determine the position of the target pipeline on the bottom
        - there should be a pipeline nearby, establish exactly where it is
        - start the search pattern for the pipeline indicated in the briefing
        - could you please track down that pipeline for the inspection team
    check_pipes:
      train:
        - check the pipes for damage
        - inspect the pipes for damage
        - check the pipes
        - inspect the pipes
        - look for damaged pipes
        - find the damaged pipe
        - check the yellow pipes
        - inspect the yellow pipes
        - examine the pipes for damage
        - search for pipe damage
        - check the pipes for damages
        - check if a pipe is damaged
        - look for the red marker on the pipes
        - examine the yellow pipes
        - check the yellow pipe
        - verify the pipes for damage
        - "check the two yellow pipes"
        - "inspect both pipes for the red marker"
        - "look for the damage marker on the pipes"
        - "find which pipe is damaged"
        - "check the pipes of the pipeline structure"
        - "I need you to inspect the pipes for damage"
        - "could you check both yellow pipes for a red marker"
        - "now comes checking the pipes for damage"
        - "search both pipes for the damage"
        - "pipe inspection: look for the red damage marker"
        - "examine both yellow pipes"
        - "detect the damaged pipe"
        - "identify the damaged pipe"
        - "find the red marker on one of the two pipes"
        - "check each yellow pipe for damage"
        - "one of the two pipes carries a red marker showing the damage, please check them and find which one"
        - "we suspect damage on the pipeline, so inspect both yellow pipes and locate the red marker"
        - "look over the yellow pipes"
        - "scan the pipes for damage"
        - "inspect the pipes connected to the pipeline structure"
        - "locate the damage on the pipes"
        - "find the damage on the yellow pipes"
        - "run the yellow pipe check"
        - "verify whether one of the pipes is damaged"
      test:
        - are any of the yellow pipes broken? look them over for the red damage marker
        - give the pipes of the structure a careful once-over for signs of damage
        - I suspect one pipe is damaged, inspect both and tell me which
        - run a damage inspection on the pipework and report the red marker
        - go see whether the yellow pipes carry any damage indication
        - "pipe integrity check: both yellow elements, looking for the marker"
        - the damaged pipe has to be identified, examine every yellow pipe
        - check the condition of the pipes even if the pipeline looks fine from afar
        - search the two yellow pipes for the red sign that marks the damage
        - determine which pipe of the structure is damaged, if any
    close_valve:
      train:
        - close the valve
        - shut the valve
        - turn off the valve
        - close the damaged pipe valve
        - shut off the valve
        - close the valve of the damaged pipe
        - turn the valve off
        - seal the valve
        - close the pipe valve
        - shut the pipe valve
        - close valve
        - make sure the valve is closed
        - turn the valve to closed
        - shut down the valve
        - close the leaking valve
        - block the valve
        - "close the valve on the damaged pipe"
        - "shut the valve of the damaged pipe"
        - "turn the valve shut"
        - "I need the valve closed"
        - "could you close the valve"
        - "next on the list is closing the valve"
        - "grab the valve and turn it off"
        - "cut off the flow by closing the valve"
        - "valve intervention: close it"
        - "close off the valve"
        - "rotate the valve to the closed position"
        - "the damaged pipe is leaking, so go to its valve and shut it"
        - "please turn off the valve connected to the damaged pipe"
        - "stop the leak by closing the valve"
        - "go close the valve"
        - "close the pipeline valve"
        - "get the valve closed"
        - "crank the valve closed"
        - "turn the valve until it is closed"
        - "intervene on the pipeline and close the valve"
        - "operate the valve to close it"
        - "shut the valve now"
        - "we have to isolate the damaged pipe, so close its valve while staying in contact with it"
        - "twist the valve off"
      test:
        - the valve must be shut, do it on the pipe that carries the damage
        - I want that valve closed right away so the leak stops
        - stop the flow by grabbing the valve and turning it off
        - please get the valve associated with the broken pipe turned off
        - "valve operations: rotate it until it is fully closed"
        - isolate the damaged section by closing its valve
        - the leak has to stop, so the correct valve should be closed
        - turn the valve handle to the closed position, whatever it takes
        - cut off the flow at the valve next to the red marker
        - close off the valve, we cannot let the pipe keep leaking
    catch_ring:
      train:
        - catch the ring
        - grab the ring
        - take the ring
        - pick up the ring
        - get the ring
        - grasp the ring
        - seize the ring
        - collect the ring
        - unhook the ring
        - hook the ring
        - catch the ring on the pipe
        - remove the ring from its housing
        - take hold of the ring
        - capture the ring
        - snatch the ring
        - grab the ring from the housing
        - "grab hold of the ring"
        - "catch the ring pole"
        - "take the ring out of its housing"
        - "pull the ring from its housing"
        - "I need you to catch the ring"
        - "could you grab the ring"
        - "the next step is catching the ring"
        - "extract the ring from its housing"
        - "clutch the ring"
        - "catch hold of the ring"
        - "get hold of the ring"
        - "pick the ring off the pipe"
        - "remove the ring"
        - "ring task: catch it"
        - "secure the ring in the gripper"
        - "use the gripper to grab the ring"
        - "go grab the ring"
        - "grab the ring and stay at depth"
        - "the ring-pole needs to be removed from its housing, so catch it"
        - "latch onto the ring"
        - "grip the ring"
        - "detach the ring from its housing"
        - "snag the ring"
        - "catch the ring next to the damaged pipe"
      test:
        - the ring sitting on the damaged pipe, I want it in your gripper
        - go and get hold of that ring, remove it from its housing
        - could you nab the ring please, carefully
        - "ring extraction: perform it with the manipulator"
        - use the gripper to take the ring off its mount
        - the ring is the next objective, secure it
        - lift the ring out of its housing but stay down here
        - capture the ring that hangs near the valve
        - your task now is to get the ring into the claw
        - pull the ring off the structure and keep it
    bring_ring_up:
      train:
        - bring the ring up
        - bring the ring to the surface
        - take the ring to the surface
        - grab the ring and come up
        - bring the ring back up
        - carry the ring to the surface
        - recover the ring to the surface
        - get the ring and surface
        - lift the ring to the surface
        - bring up the ring
        - haul the ring up
        - return the ring to the surface
        - surface with the ring
        - take the ring up
        - fetch the ring and surface
        - catch the ring and surface
        - "bring the ring to the top"
        - "take the ring up to the surface"
        - "grab the ring and surface"
        - "catch the ring and bring it up"
        - "I need the ring brought to the surface"
        - "could you bring the ring up to the surface"
        - "next up is bringing the ring to the surface"
        - "recover the ring and come up"
        - "grab the ring-pole and bring it to the surface"
        - "haul the ring to the surface"
        - "deliver the ring to the surface"
        - "take hold of the ring and ascend"
        - "collect the ring and return to the surface"
        - "bring the ring topside"
        - "ring recovery: catch it and surface"
        - "pick up the ring and emerge with it"
        - "the final task is to grab the ring and bring it up to the surface"
        - "get the ring out of its housing and rise to the surface with it"
        - "snatch the ring and head up"
        - "carry the ring up"
        - "fetch the ring up to the surface"
        - "take the ring and float up"
        - "we need the ring on the surface, so catch it and ascend"
        - "bring the ring back to the surface with you"
      test:
        - I want the ring up here with me on the boat
        - ring to the top, please, and do not drop it on the way
        - come back up holding the ring in the gripper
        - the ring should end up at the surface by the end of this
        - get that ring topside as quickly as possible
        - retrieve the ring from its housing and deliver it to the surface
        - the final goal is the ring at the surface
        - recover the ring and ascend, the mission ends there
        - take the ring and emerge
        - the ring belongs on the support vessel, bring it up
    surface:
      train:
        - surface
        - go to the surface
        - come up to the surface
        - return to the surface
        - emerge
        - rise to the surface
        - ascend to the surface
        - resurface
        - go up
        - come up
        - head to the surface
        - surface now
        - float up
        - get to the surface
        - move to the surface
        - ascend
        - "surface please"
        - "go surface"
        - "come to the surface"
        - "back to the surface"
        - "I need you to surface"
        - "could you come up to the surface"
        - "now comes surfacing"
        - "emerge to the surface"
        - "bring the vehicle to the surface"
        - "rise up"
        - "head up"
        - "ascend now"
        - "return topside"
        - "go topside"
        - "break the surface"
        - "pop up to the surface"
        - "we are done down here, so please come back up to the surface"
        - "surface the vehicle"
        - "move up to the surface"
        - "climb to the surface"
        - "start ascending to the surface"
        - "resurface now"
        - "get back to the surface"
        - "time to surface"
      test:
        - time to come up for air, end the dive
        - I want you topside now
        - break the surface please, we are done down there
        - end the dive and head straight up
        - bring yourself up to the top of the water column
        - stop everything and emerge
        - return to the surface, the battery is getting low
        - abort the descent and go back up
        - the operator requests immediate ascent to the surface
        - climb to zero depth
    check_main_pipe:
      train:
        - check the main pipe
        - inspect the main pipe
        - examine the main pipe
        - look at the main pipe
        - verify the main pipe
        - check main pipe
        - inspect main pipe
        - follow the main pipe
        - control the main pipe
        - check the condition of the main pipe
        - check the markers of the main pipe
        - inspect the main pipe markers
        - review the main pipe
        - look over the main pipe
        - scan the main pipe
        - check the principal pipe
        - "follow and inspect the main pipe"
        - "inspect the main pipe for markers"
        - "check the main pipe markers"
        - "I need the main pipe checked"
        - "could you inspect the main pipe"
        - "next on the list is checking the main pipe"
        - "follow the main pipe and look for the coloured markers"
        - "find the main pipe and check it"
        - "go along the main pipe and check its markers"
        - "look for the red and green markers on the main pipe"
        - "check the red and green markers along the main pipe"
        - "main pipe inspection"
        - "inspect the length of the main pipe"
        - "run along the main pipe looking for markers"
        - "identify the markers on the main pipe"
        - "the main pipe is six to nine meters long, follow it and detect the coloured markers on it"
        - "please follow the main pipe and locate its markers"
        - "track the main pipe"
        - "examine the main pipe markers"
        - "check out the main pipe"
        - "do the main pipe check"
        - "detect the markers on the main pipe"
        - "inspect the main pipe from one end to the other"
        - "we need to know the state of the main pipe, so follow it and check every marker"
      test:
        - how is the main pipe doing? follow it and read its coloured marker
        - give the main pipe an inspection from one end to the other
        - I would like a look at the primary pipe and its green or red marker
        - "main pipe: find it, follow it, check it"
        - go over the main pipe carefully, the markers matter
        - trace the big pipe along its length and report the marker colour
        - the principal pipe needs checking, not the yellow ones
        - find the end of the main pipe and inspect it all the way
        - what colour is the marker on the main pipe? go and check
        - run the inspection of the main pipe before surfacing
    clear_memory:
      train:
        - clear memory
        - clear the memory
        - reset the memory
        - erase the memory
        - wipe the memory
        - forget everything
        - delete the memory
        - reset your memory
        - clean the memory
        - empty the memory
        - clear your memory
        - wipe your memory
        - reset memory
        - erase memory
        - flush the memory
        - clear all memory
        - "clear the mission memory"
        - "erase all memory"
        - "I need you to clear your memory"
        - "could you reset the memory"
        - "forget everything you know"
        - "start with a blank memory"
        - "clear everything you remember"
        - "forget all previous information"
        - "purge the memory"
        - "delete everything in memory"
        - "memory reset"
        - "wipe all stored knowledge"
        - "start fresh and clear the memory"
        - "please empty your memory"
        - "erase the stored mission knowledge"
        - "clear the world memory"
        - "we are starting a new run, so clear the memory and forget all previous findings"
        - "reinitialize the memory"
        - "discard the current memory"
      test:
        - start again from a blank memory
        - forget what you know so far
        - memory wipe please
        - get rid of everything stored in memory
        - I want your memory cleared before the next run
        - drop all the knowledge gathered so far
        - begin the session again with nothing remembered
        - purge the mission memory
        - throw away everything you have learned until now
        - the memory is stale, reset it
    out_of_domain:
      train:
        - take a photo of the boat
        - dock at the charging station
        - measure water temperature
        - make me a coffee
        - what is the weather today
        - tell me a joke
        - play some music
        - measure the salinity of the water
        - record a video of the fish
        - send an email to the team
        - count the fish around you
        - refuel the support vessel
        - sample the seabed sediment
        - follow that dolphin
        - clean the camera lens
        - land on the seabed
        - print the mission report
        - recharge the batteries
        - "take a picture of the seabed"
        - "measure the water depth"
        - "check the battery level"
        - "send a status report to the base station"
        - "turn on the lights"
        - "film the coral reef"
        - "dive to twenty meters"
        - "what time is it"
        - "order a pizza"
        - "calibrate the compass"
        - "measure the current speed"
        - "deploy a sonar beacon"
        - "chase the school of fish"
        - "I need you to measure the oxygen level in the water"
        - "could you play the radio"
        - "dock with the mother ship"
        - "collect a water sample"
        - "switch on the hydrophone and listen for whales"
        - "how deep is the ocean here"
        - "pick up the trash on the seabed"
        - "translate this message into french"
        - "tow the boat back to the harbour"
        - "please open the hatch"
      test:
        - could you snap a picture of the support boat for the press
        - find a spot to dock and start charging
        - how warm is the water down there right now
        - please collect a water sample for the lab
        - film the marine life for the documentary
        - order pizza for the crew
        - drill a hole in the seabed
        - tow the broken kayak back to shore
        - tell me the score of the match
        - write a poem about the ocean

  # The 21 output patterns of thesis 7.1, plus skip. Memory lists the states under which each plan is
  # expected; fields not named take any value the constraints allow.
  plans:
    - id: waypoint_acquire
      request: reach_waypoint
      plan: [acquire target, move to waypoint]
      memory: [{target_acquired: false}]
      corrections:
        - previous: [move to waypoint]
          clarifications: [the target has not been received yet, acquire the target first]
    - id: waypoint_move
      request: reach_waypoint
      plan: [move to waypoint]
      memory: [{target_acquired: true}]
      corrections:
        - previous: [acquire target, move to waypoint]
          clarifications: [the target is already acquired, we already have the waypoint]
    - id: gate_find_two
      request: cross_gate
      plan: [find yellow buoy, find yellow buoy, pass through]
      memory: [{yellow_buoys: 0}]
      corrections:
        - previous: [pass through]
          clarifications: [no buoy of the gate has been found yet, "the gate is unknown, find both yellow buoys first"]
        - previous: [find yellow buoy, pass through]
          clarifications: [both yellow buoys are still missing, no yellow buoy is known yet and the gate needs two]
    - id: gate_find_one
      request: cross_gate
      plan: [find yellow buoy, pass through]
      memory: [{yellow_buoys: 1}]
      corrections:
        - previous: [find yellow buoy, find yellow buoy, pass through]
          clarifications: [one yellow buoy is already known, only one buoy of the gate is missing]
        - previous: [pass through]
          clarifications: [one buoy of the gate is still missing]
    - id: gate_pass
      request: cross_gate
      plan: [pass through]
      memory: [{yellow_buoys: 2}]
      corrections:
        - previous: [find yellow buoy, pass through]
          clarifications: [both buoys are already found, the gate is known so just cross it]
    - id: gate_buoys_two
      request: find_gate_buoys
      plan: [find yellow buoy, find yellow buoy]
      memory: [{yellow_buoys: 0}]
    - id: gate_buoys_one
      request: find_gate_buoys
      plan: [find yellow buoy]
      memory: [{yellow_buoys: 1}]
    - id: survey
      request: generic_survey
      plan: [survey]
    - id: map_area
      request: map_buoy_area
      plan: [map area]
      memory: [{potential_buoys: true}]
    - id: survey_map_area
      request: map_buoy_area
      plan: [survey, map area]
      memory: [{potential_buoys: false}]
      corrections:
        - previous: [map area]
          clarifications: [no potential buoys are known yet, survey first since nothing was detected]
    - id: find_pipeline
      request: find_pipeline
      plan: [find given pipeline]
    - id: check_pipes
      request: check_pipes
      plan: [check yellow pipe]
      memory: [{pipeline_found: true, damaged_pipe_found: false}]
    - id: find_check_pipes
      request: check_pipes
      plan: [find given pipeline, check yellow pipe]
      memory: [{pipeline_found: false}]
    - id: close_valve
      request: close_valve
      plan: [close valve]
      memory: [{damaged_pipe_found: true, valve_closed: false}]
    - id: find_check_close_valve
      request: close_valve
      plan: [find given pipeline, check yellow pipe, close valve]
      memory: [{pipeline_found: false}]
    - id: catch_ring
      request: catch_ring
      plan: [catch ring]
      memory: [{damaged_pipe_found: true, ring: [untouched, touched]}]
    - id: find_check_catch_ring
      request: catch_ring
      plan: [find given pipeline, check yellow pipe, catch ring]
      memory: [{pipeline_found: false}]
    - id: ring_up
      request: bring_ring_up
      plan: [catch ring, surface]
      memory: [{damaged_pipe_found: true, ring: [untouched, touched]}]
    - id: surface
      request: surface
      plan: [surface]
    - id: check_main_pipe
      request: check_main_pipe
      plan: [check main pipe]
    - id: clear_memory
      request: clear_memory
      plan: [clear memory]
      examples: 15
    - id: skip
      request: out_of_domain
      plan: [skip]
    # Failure re-planning (thesis eq. 6, 7). The PoC list has no failure prompts; these three recover from
    # the failures the World really produces (events copied from `mmf send`-style runs of the trees) and
    # share their batch with the classic examples of the same plan.
    - id: gate_after_failed_pass
      request: cross_gate
      plan: [find yellow buoy, find yellow buoy, pass through]
      prompt_type: failure
      memory: [{yellow_buoys: 0}]
      failure:
        task: pass through
        previous_response: [pass through]
        events: ["Task 'pass through' started.", Task FAILED - gate position unknown,
                 "Step 'check gate known' failed.", "Task 'pass through' failed."]
    - id: pipes_after_failed_check
      request: check_pipes
      plan: [find given pipeline, check yellow pipe]
      prompt_type: failure
      memory: [{pipeline_found: false}]
      failure:
        task: check yellow pipe
        previous_response: [check yellow pipe]
        events: ["Task 'check yellow pipe' started.", Task FAILED - pipeline structure unknown,
                 "Step 'check pipeline known' failed.", "Task 'check yellow pipe' failed."]
    - id: skip_after_empty_area
      request: map_buoy_area
      plan: [skip]
      prompt_type: failure
      memory: [{potential_buoys: false}]
      failure:
        task: map area
        previous_response: [survey, map area]
        events: ["Task 'map area' started.", Task FAILED - no potential buoys to map,
                 "Step 'check potential buoys' failed.", "Task 'map area' failed."]

# Words the lexical paraphraser may swap. No keyword of the filter is ever replaced by a word outside its
# field's keywords, or the paraphrased prompt would lose the context that decides the plan; the only
# keyword with alternatives is `waypoint`, whose alternatives select the same field.
# The thesis's schedule (batch 8 x 2, warm-up 50, linear decay, patience 3, threshold 0.05) on the
# embedded default: 5 cheap epochs train the decoder on cached encoder outputs, then 2 LoRA epochs
# (docs/training.md). About 15 minutes on 2 cores.
model:
  training:
    epochs: 7
    frozen_encoder_epochs: 5
  # RAMI's requests differ in meaning, which the pooled sentence embedding catches; the decoder reads
  # the command only through the summary and request slots (docs/training.md: validation 0.894 vs 0.885).
  backend_options: {hide_command_tokens: true, request_forcing: true}

confidence:
  synonyms:
    waypoint: [target, goal, destination]
    reach: [go to, get to, navigate to]
    cross: [go through, traverse, move through]
    find: [locate, search for, look for]
    check: [inspect, examine]
    close: [shut, turn off]
    catch: [grab, seize]
    bring: [take, carry]
    map: [chart]
    clear: [reset, erase, wipe]
  fillers: [please, now, could you, right away]

# One subtree per operation (thesis 5.1.1), built from the rami.* leaves of behaviours.py. Conditions
# (check_*) answer in one tick and say why they fail; actions take a few ticks. Retries absorb the misses of
# a survey sweep and lost receiver messages (scenarios/murky_water.yaml); surfacing has a mission-time limit.
behavior_trees:
  acquire_target:
    type: retry
    attempts: 3
    child: {type: behaviour, behaviour: rami.acquire_target}

  move_to_waypoint:
    type: sequence
    children:
      - {type: behaviour, behaviour: rami.compute_path_to_waypoint}
      - {type: behaviour, behaviour: rami.follow_path, name: reach waypoint, params: {report: Waypoint reached.}}

  find_yellow_buoy:
    type: sequence
    children:
      - {type: behaviour, behaviour: rami.check_gate_incomplete}
      - type: retry
        attempts: 3
        child: {type: behaviour, behaviour: rami.search_yellow_buoy}
      - {type: behaviour, behaviour: rami.report_gate}

  pass_through:
    type: sequence
    children:
      - {type: behaviour, behaviour: rami.check_gate_known}
      - {type: behaviour, behaviour: rami.compute_crossing_path}
      - {type: behaviour, behaviour: rami.follow_path, name: follow crossing path, params: {report: Gate crossed.}}

  survey: {type: behaviour, behaviour: rami.survey}

  map_area:
    type: sequence
    children:
      - {type: behaviour, behaviour: rami.check_potential_buoys}
      - {type: behaviour, behaviour: rami.map_area, name: verify and react to buoys}

  find_given_pipeline:
    type: retry
    attempts: 2
    child: {type: behaviour, behaviour: rami.find_given_pipeline}

  check_yellow_pipe:
    type: sequence
    children:
      - {type: behaviour, behaviour: rami.check_pipeline_known}
      - {type: behaviour, behaviour: rami.inspect_pipes}

  check_main_pipe:
    type: sequence
    children:
      - type: retry
        attempts: 2
        child: {type: behaviour, behaviour: rami.find_main_pipe}
      - {type: behaviour, behaviour: rami.follow_main_pipe}

  # Shared by close valve and catch ring: both work on the damaged pipe of the given pipeline.
  at_damaged_pipe:
    type: sequence
    children:
      - {type: behaviour, behaviour: rami.check_pipeline_known}
      - {type: behaviour, behaviour: rami.check_damaged_pipe_known}

  close_valve:
    type: sequence
    children:
      - {type: subtree, subtree: at_damaged_pipe}
      - {type: behaviour, behaviour: rami.close_valve}

  catch_ring:
    type: sequence
    children:
      - {type: subtree, subtree: at_damaged_pipe}
      - {type: behaviour, behaviour: rami.touch_ring}
      - {type: behaviour, behaviour: rami.pull_ring}

  surface:
    type: timeout
    name: surface within 5 minutes
    duration: 300
    child: {type: behaviour, behaviour: rami.surface}

  clear_memory: {type: behaviour, behaviour: rami.clear_memory}
