# yaml-language-server: $schema=../../../../../schemas/dataset-file.schema.json
# Zeno's dataset batches: one per expected output plan, with the request group that commands it, the
# memory states under which it is expected and, for plan-B batches, the failure or repeat prompt. Merged
# into the `dataset` section of ../vehicle.yaml.
#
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
