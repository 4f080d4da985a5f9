# expect: :42: model\.training\.command_paraphrases: unknown key 'command_paraphrases'
vehicle:
  name: demo
  description: A demo vehicle.
operations:
  - tag: go
    description: goes there
    subtree: go
  - tag: skip
    description: does nothing
behavior_trees:
  go:
    type: sequence
    children:
      - {type: behaviour, behaviour: core.succeed}
memory:
  - name: done
    type: bool
    default: false
    render: "{{ 'Done' if value else 'Not done' }}"
  - name: count
    type: int
    default: 0
    minimum: 0
    maximum: 2
    render: "{{ value }} of 2"
keyword_filters:
  fields:
    done: [go, done]
dataset:
  examples_per_batch: 10
  requests:
    go:
      train: [go there, move there]
      test: [please go over there]
  plans:
    - id: go
      request: go
      plan: [go]
model:
  training:
    command_paraphrases: '3'
