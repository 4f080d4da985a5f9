# TBM-1 (thesis section 5): receive and reach the waypoint, pass through the gate, map the buoy area and react
# to the buoys, survey the pipeline structure and find the damage. Phrased as an operator would type it.
name: TBM-1
description: >-
  The RAMI TBM-1 task list. Exercises a skip (an unsupported request), a repeat question (the gate is
  crossed twice) and, when the model is unsure, a clarification; "pass through" asked before any gate buoy
  is known fails and re-plans automatically.
vehicle: rami_poc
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
  - command: find the pipeline structure
    expect: [find given pipeline]
  - command: check the pipes for damage
    expect: [check yellow pipe]
