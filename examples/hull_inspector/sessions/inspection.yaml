# A short inspection day: out of the dock, find and photograph anomalies, an unsupported request, home.
name: hull inspection
description: >-
  Dive and survey from the dock, inspect and photograph what the survey found, decline an unsupported
  request, and return to the dock. A plan the model is unsure of is confirmed by the default answer.
vehicle: hull_inspector
default_answer: "yes, that is correct"
steps:
  - command: survey the hull
    expect: [dive to depth, transect hull]
  - command: inspect the anomaly and photograph it
    expect: [inspect anomaly, photograph]
  - command: clean the propeller
    expect: [skip]
  - command: return to dock
    expect: [return to dock]
