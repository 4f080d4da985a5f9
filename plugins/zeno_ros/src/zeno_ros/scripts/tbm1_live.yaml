# TBM-1 in the Zeno style (thesis 6, 7.3.2) for `mmf run zeno_ros --script` in-process or `--ros` live.
name: TBM-1 Zeno
description: >-
  Reach the goal, cross the gate, map the buoy area, react to the buoys, an unsupported request, and stop.
vehicle: zeno_ros
default_answer: "yes, that is correct"
steps:
  - command: go to the goal received from the UAV
  - command: pass through the gate
  - command: map the buoy area
  - command: make the moves around the buoys of area B
  - command: survey the pipeline structure
  - command: stop
