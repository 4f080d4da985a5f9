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

manager:
  completed_field: completed_missions

dataset:
  requests:
    skip: {train: [inspect the pipeline structure], test: [could you parse that pipeline thing]}
  plans:
    - {id: skip, request: skip, plan: [skip]}
