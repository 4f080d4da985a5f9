# yaml-language-server: $schema=../../../../schemas/vehicle.schema.json
vehicle:
  name: hull_inspector
  description: A small hover-capable vehicle that inspects a ship's hull from its dock, photographs anomalies and
    comes back to charge.

# Short, self-descriptive tags (thesis 8): the planner outputs these, each runs one subtree.
operations:
  - tag: dive to depth
    description: leaves the dock and dives beside the hull
    subtree: dive
    parameters: [{name: depth, type: float, default: 5.0, description: working depth in metres}]
  - tag: transect hull
    description: sweeps the hull bow to stern and counts the anomalies seen
    subtree: transect
  - tag: inspect anomaly
    description: closes in on the next anomaly found and measures it
    subtree: inspect
  - tag: photograph
    description: photographs what the camera faces, the last anomaly inspected
    subtree: photograph
  - tag: return to dock
    description: goes back to the dock, surfaces and charges
    subtree: return_to_dock
  - tag: abort
    description: stops the work and surfaces where the vehicle is
    subtree: abort
  - tag: skip
    description: does nothing; the request cannot be served

# Conditions first, so that a task fails at once and says why; the failure prompt then re-plans.
behavior_trees:
  underwater:
    type: behaviour
    behaviour: hull_inspector.check_submerged
  dive:
    type: sequence
    name: Dive
    children:
      - {type: behaviour, behaviour: hull_inspector.dive, params: {depth: 5.0}}
  transect:
    type: sequence
    name: Transect
    children:
      - {type: subtree, subtree: underwater}
      - {type: behaviour, behaviour: hull_inspector.check_battery}
      - {type: behaviour, behaviour: hull_inspector.transect}
  inspect:
    type: sequence
    name: Inspect
    children:
      - {type: subtree, subtree: underwater}
      - {type: behaviour, behaviour: hull_inspector.check_anomaly_pending}
      - {type: behaviour, behaviour: hull_inspector.inspect}
  photograph:
    type: sequence
    name: Photograph
    children:
      - {type: subtree, subtree: underwater}
      - {type: behaviour, behaviour: hull_inspector.photograph}
  return_to_dock:
    type: sequence
    name: Return to dock
    children:
      - {type: behaviour, behaviour: hull_inspector.return_to_dock}
  abort:
    type: sequence
    name: Abort
    children:
      - {type: behaviour, behaviour: hull_inspector.abort}
      - {type: behaviour, behaviour: core.log, params: {message: "Operator aborted the mission.", level: WARN}}

# One fact per field; each sentence reads as the operator would say it.
memory:
  - name: anomalies_found
    type: int
    default: 0
    minimum: 0
    maximum: 3
    description: anomalies the transects have found so far
    render: "{{ ['No anomaly found yet', 'One anomaly found', 'Two anomalies found', 'Three anomalies found'][value] }}"
  - name: battery
    type: str
    default: high
    choices: [high, medium, low]
    description: battery charge
    render: "Battery {{ value }}"
  - name: docked
    type: bool
    default: true
    description: whether the vehicle is at its dock
    render: "{{ 'Vehicle at the dock' if value else 'Vehicle in the water beside the hull' }}"

# Battery and dock status are in every prompt (no keywords); the anomaly count only when the command is about
# anomalies. Every variation of a request whose plan depends on the count names one of these words.
keyword_filters:
  fields:
    anomalies_found: [anomaly, anomalies, defect, defects, damage, dent, corrosion, inspect, examine]

dataset:
  examples_per_batch: 60
  clarification_ratio: 0.3
  self_reflection_per_batch: 10
  confirmations: ["yes", that is correct, confirmed, yes go ahead, correct]
  requests:
    dive:
      train: [dive, dive to working depth, go down to the hull, submerge, leave the dock and dive, get in the water]
      test: [please leave the dock and take us down beside the hull]
    transect:
      train: [survey the hull, transect the hull, sweep the hull, scan the hull from bow to stern, run a hull survey,
              do a pass along the hull]
      test: [could you run along the whole hull once and see what is there]
    inspect:
      train: [inspect the anomaly, examine the anomaly, inspect the defect, look closely at the damage,
              inspect the next anomaly, check the defect up close]
      test: [go and examine whatever anomaly there is on the hull]
    photograph:
      train: [take a photo, photograph it, take a picture, snap a picture, grab a photo, take a shot of it]
      test: [I need a picture of what you are looking at]
    inspect_photograph:
      train: [inspect the anomaly and photograph it, examine the defect and take a picture,
              inspect the damage and take a photo, photograph the anomaly after inspecting it]
      test: [examine the defect up close and then send me a photo of it]
    return:
      train: [return to dock, go back to the dock, come home, head back to base, dock now, return and charge]
      test: ["that is enough for today, bring the vehicle back to its dock"]
    abort:
      train: [abort, abort the mission, stop everything and surface, emergency surface, abort now, cancel the mission]
      test: ["something is wrong, abort the whole thing and come up"]
    out_of_domain:
      train: [clean the propeller, weld the hull plate, fly over the ship, paint the hull, tow the ship]
      test: [could you scrape the barnacles off the keel]
  plans:
    - {id: dive, request: dive, plan: [dive to depth]}
    - id: transect_from_dock
      request: transect
      plan: [dive to depth, transect hull]
      memory: [{docked: true}]
      corrections:
        - previous: [transect hull]
          clarifications: [you are still at the dock, dive first]
    - {id: transect, request: transect, plan: [transect hull], memory: [{docked: false}]}
    - id: inspect_known
      request: inspect
      plan: [inspect anomaly]
      memory: [{anomalies_found: [1, 2, 3], docked: false}]
    - id: inspect_search
      request: inspect
      plan: [transect hull, inspect anomaly]
      memory: [{anomalies_found: 0, docked: false}]
      corrections:
        - previous: [inspect anomaly]
          clarifications: [no anomaly is known yet, survey the hull first]
    - id: inspect_from_dock
      request: inspect
      plan: [dive to depth, transect hull, inspect anomaly]
      memory: [{docked: true}]
    - {id: photograph, request: photograph, plan: [photograph]}
    - id: inspect_photograph
      request: inspect_photograph
      plan: [inspect anomaly, photograph]
      memory: [{anomalies_found: [1, 2, 3], docked: false}]
    - id: search_inspect_photograph
      request: inspect_photograph
      plan: [transect hull, inspect anomaly, photograph]
      memory: [{anomalies_found: 0, docked: false}]
    - {id: return, request: return, plan: [return to dock]}
    - {id: abort, request: abort, plan: [abort]}
    - {id: skip, request: out_of_domain, plan: [skip]}
    # A transect that fails on a low battery goes home. The events are those the failure prompt really shows
    # (run dive, transect, transect on scenarios/low_battery.yaml).
    - id: home_after_low_battery
      request: transect
      plan: [return to dock]
      prompt_type: failure
      memory: [{battery: low, docked: false}]
      failure:
        task: transect hull
        previous_response: [transect hull]
        events: ["Task 'transect hull' started.", Task FAILED - battery low, "Step 'check battery' failed.",
                 "Task 'transect hull' failed."]

confidence:
  synonyms:
    hull: [ship's hull]
    photo: [picture, shot]
    return: [go back]
  fillers: [please, now, could you]

manager:
  repeat_check_tags: [transect hull, inspect anomaly]
