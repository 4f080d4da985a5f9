# yaml-language-server: $schema=../../../../schemas/vehicle.schema.json
vehicle:
  name: zeno_ros
  description: The Zeno AUV in a 2D simulator, with missions configured in missions.yaml (thesis section 6).
operations:
  - {tag: skip, description: does nothing; the request cannot be served}
dataset:
  requests:
    skip: {train: [inspect the pipeline structure], test: [could you parse that pipeline thing]}
  plans:
    - {id: skip, request: skip, plan: [skip]}
