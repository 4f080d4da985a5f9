# An AUV whose executive runs missions as an actionlib action server (auv_msgs/Mission): YAML only.
transport: ros1_action
messages: msg                # msg/auv_msgs/Mission.action; its seven messages are derived at run time
action:
  name: /auv/mission         # goals on /auv/mission/goal, cancels on /auv/mission/cancel, ...
  type: auv_msgs/Mission
  table: tags.yaml           # each tag's goal fields
  stop_tags: [stop]          # cancels the running goal instead of sending one
  deadline_s: 4.0            # the executive aborts a goal stamped more than 4 s before it could begin it
feedback:
  text_field: message        # every feedback line becomes a mission event
result:
  reason_field: detail
  state_field: outcome       # the executive's own verdict decides SUCCESS or FAILURE
  states: {DONE: SUCCESS, FAILED: FAILURE}
  memory: {contacts_found: contacts}
log:
  topic: /rosout
  nodes: [/auv_executive]
timeouts:
  link_lost_s: 3.0           # the action server's status topic (5 Hz) is the heartbeat
  start_s: 5.0
  cancel_s: 2.0
