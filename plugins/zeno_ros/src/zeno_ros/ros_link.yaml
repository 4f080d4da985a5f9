# Zeno's live mission interface (mmf vehicle zeno_ros --ros / mmf send|run zeno_ros --ros), see docs/ros.md.
# The same file format ports a vehicle that already has a ROS mission interface with YAML only.
transport: ros1
messages: msg            # msg/zeno_msgs/SetInfoMissionManager.msg, generated with genpy at run time
start:
  topic: /zeno/simm
  type: zeno_msgs/SetInfoMissionManager
  table: missions.yaml   # each tag's SIMM fields (and the make-move aliases)
  tag_field: name
  id_field: mission_id   # the manager writes a fresh id per start
  ignore_fields: [description]
  stop_fields: {mission_tag: 4}
  cancel_fields: {mission_tag: 0}   # drop the start with this mission_id (0 is no mission kind)
  give_up: cancel        # a start that does not begin within start_s is cancelled by its id
  deadline_s: 4.0        # the vehicle side refuses a start stamped more than 4 s ago
status:
  topic: /mission_status
  type: mmf_msgs/MissionStatus
  id_field: mission_id
  tag_field: mission_tag
  state_field: status
  reason_field: reason
log:
  topic: /rosout
  nodes: [/bt_manager, /guidance_manager, /perception, /zeno_ros_vehicle]
objects:
  topic: /mission_objects
  type: mmf_msgs/MissionObjects
  memory: {buoys_found: colors}
heartbeat:
  topic: /odom
  type: nav_msgs/Odometry
timeouts:
  link_lost_s: 3.0
  start_s: 5.0
  cancel_s: 2.0
