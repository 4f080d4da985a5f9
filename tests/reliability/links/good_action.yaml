transport: ros1_action
messages: msg
action: {name: /corpus/mission, type: link_msgs/Mission, table: tables/goals.yaml, stop_tags: [stop], deadline_s: 4.0}
feedback: {text_field: message}
result: {reason_field: detail, state_field: outcome, states: {DONE: SUCCESS, FAILED: FAILURE}, memory: {contacts_found: contacts}}
