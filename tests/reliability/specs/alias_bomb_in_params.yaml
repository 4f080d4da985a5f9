# expect: YAML aliases expand to more than
x-lol: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]
x-b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]
x-c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]
x-d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]
x-e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]
x-f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]
x-g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]
x-h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]
x-i: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]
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
      - {type: behaviour, behaviour: core.succeed, params: {ticks: *i}}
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
