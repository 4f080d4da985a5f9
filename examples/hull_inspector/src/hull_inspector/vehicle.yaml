# yaml-language-server: $schema=file:///work/main/schemas/vehicle.schema.json
vehicle:
  name: hull_inspector
  description: A new vehicle; describe what it does in one or two sentences.

operations:
  - tag: hold position
    description: keeps the vehicle still for a moment
    subtree: hold_position
  - tag: report status
    description: reports the vehicle status to the operator
    subtree: report_status
  - tag: skip
    description: does nothing; the request cannot be served

behavior_trees:
  hold_position:
    type: sequence
    name: Hold position
    children:
      - {type: behaviour, behaviour: hull_inspector.hold_position, params: {ticks: 3}}
  report_status:
    type: sequence
    name: Report status
    children:
      - {type: behaviour, behaviour: core.log, params: {message: "Status reported."}}

memory:
  - name: held
    type: bool
    default: false
    description: whether the vehicle has held position this mission
    render: "{{ 'Position held' if value else 'Position not held yet' }}"

keyword_filters:
  fields:
    held: [hold, position, still]

dataset:
  examples_per_batch: 20
  requests:
    hold:
      train: [hold position, stay where you are, keep still, hold your position please, do not move]
      test: [could you just stay put where you are for a moment]
    status:
      train: [report status, give me a status report, how are you doing, status please, send your status]
      test: [tell me how things are going on board right now]
    unsupported:
      train: [make me a coffee, sing a song, fly to the moon, paint the hull, order a pizza]
      test: [would you mind baking a cake for the crew]
  plans:
    - {id: hold, request: hold, plan: [hold position]}
    - {id: status, request: status, plan: [report status]}
    - {id: skip, request: unsupported, plan: [skip]}
