# yaml-language-server: $schema=../../../schemas/vehicle.schema.json
# A glider reached over two string topics (ros_link.yaml beside this file): it runs its missions itself, so
# the operations name no subtree. `mmf send vehicle.yaml --ros "survey the box"` needs no model.
vehicle:
  name: string_glider
  description: An underwater glider with a plain string mission interface.

operations:
  - {tag: survey the box, description: flies the survey box pattern}
  - {tag: go to the waypoint, description: glides to waypoint 1}
  - {tag: come home, description: returns to the recovery point}
  - {tag: abort, description: aborts the running mission}
  - {tag: skip, description: does nothing; the request cannot be served}

memory:
  - name: completed_missions
    type: list
    default: []
    render: "Previous missions: {{ value | join(', ') if value else 'none' }}"

manager:
  completed_field: completed_missions

dataset:
  examples_per_batch: 10
  requests:
    survey:
      train: [survey the box, fly the box pattern, do the survey box]
      test: [could you fly the survey pattern]
    waypoint:
      train: [go to the waypoint, glide to waypoint one, head for the waypoint]
      test: [make your way to the first waypoint]
    home:
      train: [come home, return to the recovery point, head back]
      test: [come back to the boat please]
    unsupported:
      train: [make me a coffee, sing a song, paint the hull]
      test: [would you bake a cake]
  plans:
    - {id: survey, request: survey, plan: [survey the box]}
    - {id: waypoint, request: waypoint, plan: [go to the waypoint]}
    - {id: home, request: home, plan: [come home]}
    - {id: skip, request: unsupported, plan: [skip]}
