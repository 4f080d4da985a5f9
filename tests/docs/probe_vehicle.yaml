# A tiny vehicle for the hook tests: one subtree with a plugin leaf, one memory field, the lookup backend.
vehicle:
  name: probe_vehicle
  description: Exercises every hook of mmframework.
model:
  backend: probe-lookup
operations:
  - {tag: ping, description: pings the probe world, subtree: ping}
  - {tag: skip, description: does nothing}
behavior_trees:
  ping:
    type: sequence
    children:
      - {type: behaviour, behaviour: probe.ping}
memory:
  - name: pinged
    type: bool
    default: false
    render: "{{ 'Pinged' if value else 'Not pinged yet' }}"
keyword_filters:
  fields:
    pinged: [ping]
confidence:
  paraphraser: probe-echo
dataset:
  examples_per_batch: 4
  self_reflection_per_batch: 0
  requests:
    ping:
      train: [ping the world, send a ping]
      test: [could you ping it]
    other:
      train: [make coffee, sing]
      test: [bake a cake]
  plans:
    - {id: ping, request: ping, plan: [ping]}
    - {id: skip, request: other, plan: [skip]}
