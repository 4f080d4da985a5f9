# TBM-2 (thesis section 5): follow and inspect the main pipe, then intervene on the pipeline structure:
# close the valve of the damaged pipe, grab the ring and bring it to the surface.
name: TBM-2
description: >-
  The RAMI TBM-2 task list, starting with an empty memory: the valve request has to find and check the
  pipeline first. A stop interrupts the surfacing, which is then asked again.
vehicle: rami_poc
default_answer: "yes, that is correct"
steps:
  - command: follow the main pipe and check its markers
    expect: [check main pipe]
  - command: close the valve on the damaged pipe
    expect: [find given pipeline, check yellow pipe, close valve]
  - command: catch the ring
    expect: [catch ring]
  - command: surface
    stop_after_ticks: 1
    expect: [surface]
  - command: go up to the surface now
    expect: [surface]
