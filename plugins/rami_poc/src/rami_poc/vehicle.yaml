# yaml-language-server: $schema=../../../../schemas/vehicle.schema.json
vehicle:
  name: rami_poc
  description: Proof-of-concept vehicle for the RAMI 2025 tasks (thesis section 5).
operations:
  - {tag: surface, description: emerges to surface (with the ring)}
  - {tag: skip, description: does nothing; the request cannot be served}
dataset:
  requests:
    surface: {train: [surface], test: [go up to the surface now]}
  plans:
    - {id: surface, request: surface, plan: [surface]}
