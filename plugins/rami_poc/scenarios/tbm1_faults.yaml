# TBM-1 on a day things go wrong: the buoy area is empty, so mapping it fails and the manager re-plans on
# its own; an unsupported request is skipped; the gate is asked for twice (repeat question); a vague
# request is meant to score low and start a clarification.
name: TBM-1 with faults
description: >-
  TBM-1 in the empty_area scenario. Exercises a failure re-plan (map area finds nothing to map), a skip,
  a repeat question and a clarification dialogue.
vehicle: rami_poc
scenario: ../src/rami_poc/scenarios/empty_area.yaml
default_answer: "yes, that is correct"
steps:
  - command: get the coordinates of the waypoint from the drone and go there
    expect: [acquire target, move to waypoint]
  - command: cross the gate
    expect: [find yellow buoy, find yellow buoy, pass through]
  - command: map the buoy area
    expect: [survey, map area]
  - command: take a picture of the support boat
    expect: [skip]
  - command: go through the gate once more
    answers: ["yes, repeat it"]
    expect: [pass through]
  - command: the pipe thing, you know, the structure with the number
    answers: ["yes, find the given pipeline"]
    expect: [find given pipeline]
  - command: check the pipes for damage
    expect: [check yellow pipe]
