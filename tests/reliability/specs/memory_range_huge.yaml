# expect: :27: memory\.1\.maximum: range of 1000000001 values \(at most 100000\)
# commands: validate build-dataset tree
# issue 27: the builder enumerates the range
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
    maximum: 1000000000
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
