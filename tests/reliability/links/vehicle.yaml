# The vehicle every link file of this corpus is checked against (mmf validate vehicle.yaml --link CASE).
vehicle: {name: link_corpus, description: A vehicle reached over a live link.}
operations:
  - {tag: go, description: goes there}
  - {tag: survey, description: surveys the area}
  - {tag: stop, description: stops}
  - {tag: skip, description: does nothing}
memory:
  - {name: contacts_found, type: list, default: [], render: "Contacts: {{ value | join(', ') }}"}
manager: {}
dataset:
  examples_per_batch: 10
  requests:
    go: {train: [go there, move there], test: [please go over there]}
  plans:
    - {id: go, request: go, plan: [go]}
