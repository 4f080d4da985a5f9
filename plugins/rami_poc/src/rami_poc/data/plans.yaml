# yaml-language-server: $schema=../../../../../schemas/dataset-file.schema.json
# RAMI's dataset batches: one per expected output plan, with the request group that commands it and the
# memory states under which it is expected. Merged into the `dataset` section of ../vehicle.yaml.
#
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
    # Three times a plan batch: the writers' ~800 refusals (near misses first) need room; the test set keeps
    # its 10 examples.
    examples: 300
    test_examples: 10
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
