# A glider whose mission interface is two std_msgs/String topics, exactly as it is: YAML only.
# Starts: the mission name on /glider/start_mission. Statuses: "<mission>:<RUNNING|SUCCESS|FAILURE>" on
# /glider/mission_status. No ids, so a start is matched to the next status that names its mission
# (docs/ros.md: what that cannot guarantee).
transport: ros1
start:
  topic: /glider/start_mission
  type: std_msgs/String
  table: tags.yaml           # the glider's name for each mission, in the `data` field
  stop_fields: {data: abort} # the glider's "abort" ends whatever it runs
  give_up: stop              # no ids: a start not begun in time is given up with the stop message
status:
  topic: /glider/mission_status
  type: std_msgs/String
  text_field: data
  pattern: '(?P<tag>[^:]+):(?P<state>[A-Z]+)'
  echoes_field: data         # the status names the mission as the start did (survey_box), not by its tag
  states: {RUNNING: RUNNING, SUCCESS: SUCCESS, FAILURE: FAILURE}
timeouts:
  link_lost_s: 3.0           # no heartbeat topic: lost when nothing subscribes to the start topic
  start_s: 5.0
  cancel_s: 2.0
