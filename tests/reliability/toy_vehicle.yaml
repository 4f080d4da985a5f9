# The toy vehicle of tests/confidence with a backend the CLI host knows: build-dataset needs no model.
vehicle:
  name: toy_gate
  description: A toy vehicle that crosses a gate, catches a ring and surfaces.
model:
  backend: minilm-seq2seq
operations:
  - {tag: find yellow buoy, description: looks for one yellow buoy}
  - {tag: pass through, description: passes through the gate}
  - {tag: catch ring, description: catches the ring}
  - {tag: surface, description: goes up to the surface}
  - {tag: skip, description: does nothing}
memory:
  - name: buoys_found
    type: int
    default: 0
    minimum: 0
    maximum: 2
    render: "{{ value }} yellow buoys of the gate found"
  - name: ring_caught
    type: bool
    default: false
    render: "{{ 'The ring is caught' if value else 'The ring is not caught' }}"
keyword_filters:
  fields:
    buoys_found: [gate, buoy, buoys]
    ring_caught: [ring]
confidence:
  synonyms:
    pass through: [go through, cross]
    gate: [portal]
    catch: [grab, take]
    go up: [rise, ascend]
  fillers: [please, now]
dataset:
  examples_per_batch: 8
  requests:
    gate:
      train: [pass through the gate, go through the gate, cross the gate]
      test: [get yourself through that gate]
    ring:
      train: [catch the ring, grab the ring]
      test: [the ring needs catching]
    surface:
      train: [surface, go up to the surface]
      test: [time to come up]
  plans:
    - {id: gate_ready, request: gate, plan: [pass through], memory: [{buoys_found: 2}]}
    - id: gate_search
      request: gate
      plan: [find yellow buoy, find yellow buoy, pass through]
      memory: [{buoys_found: 0}]
    - {id: ring, request: ring, plan: [catch ring], memory: [{ring_caught: false}]}
    - {id: surface, request: surface, plan: [surface]}
