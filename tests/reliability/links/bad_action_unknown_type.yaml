# expect: bad_action_unknown_type\.yaml:4: action\.type: message type 'link_msgs/PatrolGoal': no installed package has it and no link_msgs/PatrolGoal\.msg is shipped
transport: ros1_action
messages: msg
action: {name: /corpus/mission, type: link_msgs/Patrol, table: tables/goals.yaml, stop_tags: [stop], deadline_s: 4.0}
feedback: {text_field: message}
result: {reason_field: detail, state_field: outcome, states: {DONE: SUCCESS, FAILED: FAILURE}, memory: {contacts_found: contacts}}
