# yaml-language-server: $schema=../../../schemas/vehicle.schema.json
# An AUV reached over actionlib (ros_link.yaml beside it): its executive runs the missions (no subtrees).
vehicle:
  name: actionlib_auv
  description: An AUV whose mission executive is an actionlib action server.

operations:
  - {tag: survey area, description: surveys the area around the vehicle and reports contacts}
  - {tag: inspect hull, description: inspects the hull of the ship alongside}
  - {tag: hold station, description: holds its position until the mission ends}
  - {tag: return home, description: returns to the recovery point}
  - {tag: survey and return, description: surveys the area then returns home}
  - {tag: stop, description: stops the running mission}
  - {tag: skip, description: does nothing; the request cannot be served}

memory:
  - name: contacts_found
    type: list
    default: []
    render: "Contacts found so far: {{ value | join(', ') if value else 'none' }}"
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
      train: [survey the area, look around for contacts, scan the surroundings]
      test: [could you survey the area around you]
    inspect:
      train: [inspect the hull, check the ship's hull, look at the hull]
      test: [please have a look at the hull of that ship]
    home:
      train: [come back home, return to the recovery point, go home]
      test: [head back to where we pick you up]
    unsupported:
      train: [make me a coffee, sing a song, paint the hull]
      test: [would you bake a cake]
  plans:
    - {id: survey, request: survey, plan: [survey area]}
    - {id: inspect, request: inspect, plan: [inspect hull]}
    - {id: home, request: home, plan: [return home]}
    - {id: skip, request: unsupported, plan: [skip]}
